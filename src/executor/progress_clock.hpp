// The reference clock: which plan time the robot is asked to be at. It runs at the plan's
// own rate while the robot keeps up, slows as the robot falls behind along the track, and
// waits at planned stops until the robot has settled, so a slow wheel turns into a pause
// rather than a jump in the reference.
//
// How to use it: ProgressClock clock(reference, settings, start); each period call
// advance(dt, robot_pose, robot_speed) and read progress() and the returned status.
// It does not look at cross-track error or faults: the loop does.
#pragma once

#include "executor/reference.hpp"
#include "executor/run_options.hpp"

namespace kerf::executor {

enum class ClockStatus {
  Ok,       // plan time advanced at rate 1
  Waiting,  // the robot lags: plan time advanced slower, or not at all
  Hold,     // inside a planned stop, or held at its end until the robot settles
  Done,     // the end of the plan is reached and the robot has settled
};

// The rate plan time runs at, for an along-track lag (mm, positive = robot behind):
// 1 up to lag_full_rate, 0 from lag_zero_rate, linear between.
double progress_rate(double lag, double lag_full_rate, double lag_zero_rate);

class ProgressClock {
 public:
  ProgressClock(const Reference& reference, const ControlSettings& settings, double start);

  // Advances by dt (s) of run time. robot: the estimated pose now; speed: its speed (mm/s).
  ClockStatus advance(double dt, const Pose2& robot, double speed);
  double progress() const { return progress_; }
  double lag() const { return lag_; }  // mm, from the last advance

 private:
  const Reference& reference_;
  ControlSettings settings_;
  // Plan time at which the next planned stop (or the end) begins, after t.
  double next_stop_start(double t) const;
  double progress_;
  double lag_ = 0.0;
  double held_ = 0.0;    // s spent held at a stop's end (or the plan's) waiting to settle
  // The stop the robot was last seen still in (its start time): once still during a stop, it
  // may leave at the stop's end even if a wheel started early (a reversal command sent ahead).
  double settled_stop_ = -1.0;
  double travel_ = 1.0;  // +1 forward, -1 reverse: the direction of the last moving instant
};

// Along-track lag (mm) of `robot` behind the reference pose: positive when behind, taken
// along the reference heading times `travel` (+1 forward, -1 reversing).
double along_track_lag(const Pose2& ref, const Pose2& robot, double travel);

}  // namespace kerf::executor
