// Measures each wheel's actual speed from the poses and pairs it with the commands that
// caused it, for the wheel-command layer's estimator. A measurement is made only from a
// window in which both wheels ran steadily one way above the dead band, with no reversal
// pause nearby, so that what is measured is the calibration and not a transient.
//
// How to use it: record() every command sent; each period, observe() gives a measurement or
// nothing. It does not update anything itself.
#pragma once

#include <deque>
#include <optional>
#include <span>

#include "executor/pose_feed.hpp"

namespace kerf::executor {

struct WheelObservation {
  double left_command = 0.0, left_measured = 0.0;    // mm/s
  double right_command = 0.0, right_measured = 0.0;  // mm/s
};

struct WheelObserverSettings {
  double window = 0.5;           // s of poses per measurement
  double delay = 0.0;            // s from a command to its effect on the measured poses
  double quiet_after_pause = 2.5; // s after a stop or reversal before measuring again
  double dead_band = 5.0;        // mm/s of command
  double wheel_base = 258.0;     // mm
};

class WheelObserver {
 public:
  explicit WheelObserver(const WheelObserverSettings& settings) : s_(settings) {}
  // A command sent at clock time t. steady: sent by the tracking controller (not a hold).
  void record(double t, int left, int right, bool steady);
  // A measurement at clock time `now` from the poses of the last window, if the commands
  // allow one.
  std::optional<WheelObservation> observe(double now, std::span<const PoseSample> poses);

 private:
  struct Sent {
    double t;
    int left, right;
    bool steady;
  };
  WheelObserverSettings s_;
  std::deque<Sent> sent_;
  double last_unsteady_ = -1e9;  // clock s of the last command that was not steady
};

}  // namespace kerf::executor
