// The wheel-command layer: from the wheel speeds the controller wants to the integer mm/s
// the motors are sent, for motors that are not ideal. Per wheel it
//   - inverts a calibration actual = gain * command + offset (commands below the dead band
//     give no motion), refined online by a recursive least-squares estimator from the
//     measured motion;
//   - rounds to integer mm/s by error diffusion, so the mean speed is the wanted one even
//     where the dead band or the resolution leaves only coarse values;
//   - never turns a wheel against its planned direction (each reversal costs the motor a
//     pause), commanding zero instead, and does not reverse a wheel for less planned travel
//     than kMinReversalTravel (the pause would cost more than the travel);
//   - keeps track of each motor's direction and reversal pause (wheel_reversal.hpp);
//   - at a planned stop before a wheel reverses, can send a command in the new direction
//     early, timed so that the motor's reversal pause ends as the plan moves again.
//
// How to use it: WheelCommandLayer layer(settings, dwell); each period
//   cmd = layer.command(wanted, ff, ahead)   (or layer.hold(...) during a stop), send cmd.left,
//   cmd.right, and feed measurements with layer.observe(...) when the motion is known.
// It does not talk to the robot or know the plan beyond the feed-forward it is given.
#pragma once

#include <array>

#include "executor/mpc/mpc.hpp"
#include "executor/run_options.hpp"
#include "executor/wheel_reversal.hpp"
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

// Planned wheel travel (mm) below which a wheel is not reversed: held still, it misses at
// most this much travel (half of it at the blade); reversed, it pauses at least 0.75 s and
// the MPC may then ask it the other way again. Measured on the cardioid at K = 1 (two seeds):
// 2.5 mm over a 10 s look-ahead gave a peak of 1.5 to 1.6 mm; 1 mm over 3 s reversed the
// inner wheel for the S saw-tooth's short moves (13 to 15 mm); a speed threshold instead
// held the inner wheels of the Rmin links and they drifted 4 mm. Pinned by
// RunWheelCommands.ASlowInnerWheelIsNotReversedAndTurnsNothingDuringTheStop.
inline constexpr double kMinReversalTravel = 2.5;  // mm
inline constexpr WheelSpeeds kFarAhead{1e9, 1e9};  // mm: travel not known, always worth it

class WheelCommandLayer {
 public:
  WheelCommandLayer(const ControlSettings& settings, const formats::DwellLaw& dwell);

  // Commands for the wanted wheel speeds, given the plan's feed-forward for this step (its
  // signs are the wheels' planned directions; 0 = the wheel should not turn) and `ahead`,
  // each wheel's planned travel (mm, signed) before the plan stops it or turns it back
  // (unknown: kFarAhead).
  WheelCommand command(WheelSpeeds wanted, WheelSpeeds ff, WheelSpeeds ahead = kFarAhead);
  // During a planned stop that ends in `time_left` s, after which each wheel is planned to
  // travel `next` (mm, signed) before the plan stops it or turns it back: zero, or for a
  // wheel that will reverse, the early command in its new direction once the time left is
  // the motor's pause, and zero again once that pause is served.
  WheelCommand hold(double time_left, WheelSpeeds next);
  // A measured mean speed of each wheel over a window during which the mean commands were
  // `left`, `right` (all of one sign, above the dead band).
  void observe(double left_command, double left_measured, double right_command, double right_measured);
  // Forget the rounding residue (after a stop).
  void reset_rounding();

  WheelCalibration calibration(int wheel) const;  // 0 left, 1 right
  // The way the wheel's motor turns now (+1, -1, 0 before it first moved), and the sign of a
  // reversal whose pause is being served (0: none).
  int direction(int wheel) const { return reversal_[wheel].committed(); }
  int reversing(int wheel) const { return reversal_[wheel].pending(); }

 private:
  int round_wheel(int wheel, double wanted, double ff, double ahead);
  int serve_reversal(int wheel, int allowed, double target);
  int round_to_command(int wheel, int allowed, double target);
  int prearm_wheel(int wheel, double time_left, double next);
  int prearm_fresh(int wheel, double time_left, int want);
  bool worth_reversing(int wheel, double planned_travel) const;
  void sent(int wheel, int command);

  ControlSettings settings_;
  formats::DwellLaw dwell_;
  std::array<WheelEstimator, 2> estimators_;
  std::array<double, 2> residue_{0.0, 0.0};  // mm/s of actual speed owed by the rounding
  std::array<WheelReversal, 2> reversal_;
  std::array<int, 2> prearmed_{0, 0};        // the early command being held, per wheel
};

}  // namespace kerf::executor
