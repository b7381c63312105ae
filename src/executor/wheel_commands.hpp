// The wheel-command layer: from the wheel speeds the controller wants to the integer mm/s
// the motors are sent, for motors that are not ideal. Per wheel it
//   - inverts a calibration actual = gain * command + offset (commands below the dead band
//     give no motion), refined online by a recursive least-squares estimator from the
//     measured motion;
//   - rounds to integer mm/s by error diffusion, so the mean speed is the wanted one even
//     where the dead band or the resolution leaves only coarse values;
//   - never turns a wheel against its planned direction (each reversal costs the motor a
//     pause), commanding zero instead;
//   - at a planned stop before a wheel reverses, can send a command in the new direction
//     early, timed so that the motor's reversal pause ends as the plan moves again.
//
// How to use it: WheelCommandLayer layer(settings, dwell); each period
//   cmd = layer.command(wanted, ff)   (or layer.prearm(...) during a stop), send cmd.left,
//   cmd.right, and feed measurements with layer.observe(...) when the motion is known.
// It does not talk to the robot or know the plan beyond the feed-forward it is given.
#pragma once

#include <array>

#include "executor/mpc/mpc.hpp"
#include "executor/run_options.hpp"
#include "formats/profile.hpp"

namespace kerf::executor {

// actual = gain * command + offset for |command| >= dead_band, else 0 (mm/s).
struct WheelCalibration {
  double gain = 1.0;
  double offset = 0.0;    // mm/s
  double dead_band = 0.0; // mm/s of command
  double actual(int command) const;
};

// Two-parameter recursive least squares of actual = gain * command + offset, with
// exponential forgetting and a prior that keeps it near the profile's values until the
// data say otherwise.
class WheelEstimator {
 public:
  explicit WheelEstimator(const WheelCalibration& prior);
  // One measurement: the mean command over a window and the measured mean speed (mm/s).
  void update(double command, double measured);
  const WheelCalibration& calibration() const { return cal_; }
  int updates() const { return updates_; }

 private:
  WheelCalibration cal_;
  WheelCalibration prior_;
  std::array<double, 4> p_;  // covariance, row-major 2x2
  int updates_ = 0;
};

struct WheelCommand {
  int left = 0, right = 0;  // mm/s, as sent
  WheelSpeeds expected;     // the actual speeds the calibration predicts for them
};

class WheelCommandLayer {
 public:
  WheelCommandLayer(const ControlSettings& settings, const formats::DwellLaw& dwell);

  // Commands for the wanted wheel speeds, given the plan's feed-forward for this step (its
  // signs are the wheels' planned directions; 0 = the wheel should not turn).
  WheelCommand command(WheelSpeeds wanted, WheelSpeeds ff);
  // During a planned stop that ends in `time_left` s, after which the wheels start at `next`
  // (mm/s, their first moving feed-forward): zero, or for a wheel that will reverse, the
  // early command in its new direction once the time left is the motor's pause.
  WheelCommand hold(double time_left, WheelSpeeds next);
  // A measured mean speed of each wheel over a window during which the mean commands were
  // `left`, `right` (all of one sign, above the dead band).
  void observe(double left_command, double left_measured, double right_command, double right_measured);
  // Forget the rounding residue (after a stop).
  void reset_rounding();

  WheelCalibration calibration(int wheel) const;  // 0 left, 1 right
  int direction(int wheel) const { return direction_[wheel]; }

 private:
  int round_wheel(int wheel, double wanted, double ff);
  int prearm_wheel(int wheel, double time_left, double next);

  ControlSettings settings_;
  formats::DwellLaw dwell_;
  std::array<WheelEstimator, 2> estimators_;
  std::array<double, 2> residue_{0.0, 0.0};  // mm/s of actual speed owed by the rounding
  std::array<int, 2> direction_{0, 0};       // sign of the last command that moved the wheel
  std::array<int, 2> prearmed_{0, 0};        // the early command being held, per wheel
};

}  // namespace kerf::executor
