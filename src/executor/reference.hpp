// The plan as a reference to track: the trajectory's rows interpolated by time, the
// horizon of reference steps for the MPC, the feed-forward wheel speeds, and the signed
// cross-track distance of a pose from the planned path.
//
// How to use it: Reference ref(trajectory, wheel_base); ref.at(t) for one instant,
// ref.horizon(t0, step, n) for the MPC, ref.cross_track(pose, near_t) for the log.
// It does not decide how fast plan time runs: progress_clock.hpp does.
#pragma once

#include <vector>

#include "executor/mpc/mpc.hpp"
#include "formats/trajectory.hpp"

namespace kerf::executor {

struct ReferenceSample {
  Pose2 pose;
  double v = 0.0;      // mm/s, signed
  double kappa = 0.0;  // 1/mm
  Motion motion = Motion::Stopped;
  int section = -1;
  char kind = 'L';
};

// A planned stop: plan time [t0, t1] during which the blade stands still.
struct StopInterval {
  double t0 = 0.0, t1 = 0.0;
};

// Feed-forward wheel speeds for speed v along curvature kappa: v (1 -+ kappa * b / 2).
WheelSpeeds feed_forward(double v, double kappa, double wheel_base);

class Reference {
 public:
  // Throws std::invalid_argument for a trajectory with fewer than one row.
  Reference(formats::Trajectory trajectory, double wheel_base);

  double start_time() const { return trajectory_.rows.front().t; }
  double end_time() const { return trajectory_.rows.back().t; }
  // Linear interpolation of the rows around t (clamped to the plan's span).
  ReferenceSample at(double t) const;
  // n steps of `step` seconds from t0: step k ends at t0 + (k+1) step.
  std::vector<ReferenceStep> horizon(double t0, double step, int n) const;
  // The motion over [ta, tb]: Stopped only if the plan stands still all that time.
  Motion motion_over(double ta, double tb) const;
  // Signed distance (mm, left of the reference heading positive) from p to the path
  // traced between plan times near_t - window and near_t + window.
  double cross_track(const Pose2& p, double near_t, double window) const;
  // The planned stop containing t, if any.
  const StopInterval* stop_at(double t) const;
  const std::vector<StopInterval>& stops() const { return stops_; }
  const formats::Trajectory& trajectory() const { return trajectory_; }

 private:
  size_t segment(double t) const;  // i with rows[i].t <= t < rows[i+1].t (clamped)
  formats::Trajectory trajectory_;
  double wheel_base_;
  std::vector<StopInterval> stops_;
};

}  // namespace kerf::executor
