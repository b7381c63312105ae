// What the poses say about the robot's motion, and where it will be: a noise-reducing mean
// of the recent poses, a least-squares fit of its velocity, and a prediction forward over
// the latencies with the wheel speeds already commanded.
//
// How to use it: each period take the recent poses (PoseFeed::snapshot), mean_pose() them,
// record() every command sent in a CommandHistory, and predict() from the mean's instant to
// the instant the next command takes effect. Nothing here talks to the robot.
#pragma once

#include <deque>
#include <optional>
#include <span>

#include "executor/mpc/mpc.hpp"
#include "executor/pose_feed.hpp"

namespace kerf::executor {

struct TimedPose {
  double t = 0.0;  // clock s: the instant the pose describes
  Pose2 pose;
};

// Mean of the samples (position and unwrapped heading), at the mean instant, which is each
// sample's arrival minus `latency`. nullopt for no samples.
std::optional<TimedPose> mean_pose(std::span<const PoseSample> samples, double latency);

struct MotionFit {
  double vx = 0.0, vy = 0.0;  // mm/s
  double omega = 0.0;         // rad/s
  double speed() const;
};

// Least-squares straight-line fit of x, y and theta against arrival time. nullopt with fewer
// than 3 samples or no time span.
std::optional<MotionFit> fit_motion(std::span<const PoseSample> samples);

// The wheel speeds commanded, from the instant each takes effect.
class CommandHistory {
 public:
  // Wheel speeds the robot is expected to run at from clock time t_effective on.
  void record(double t_effective, WheelSpeeds speeds);
  // The pose at t_to, starting from `from` at t_from, driving the recorded speeds (zero
  // before the first record). Exact circular arcs between changes.
  Pose2 predict(const TimedPose& from, double t_to, double wheel_base) const;
  // Forget records that took effect before t (keeping the one in force at t).
  void prune(double t);

 private:
  struct Entry {
    double t;
    WheelSpeeds speeds;
  };
  std::deque<Entry> entries_;
};

// One constant-speed arc of the differential drive over dt seconds.
Pose2 drive_arc(const Pose2& from, WheelSpeeds speeds, double dt, double wheel_base);

}  // namespace kerf::executor
