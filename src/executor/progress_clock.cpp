#include "executor/progress_clock.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::executor {

namespace {
// Held just short of a stop, so that stop_at() does not yet count the robot as inside it.
constexpr double kBeforeStop = 1e-9;  // s of plan time
}  // namespace

double progress_rate(double lag, double lag_full_rate, double lag_zero_rate) {
  if (lag <= lag_full_rate) return 1.0;
  if (lag >= lag_zero_rate) return 0.0;
  return (lag_zero_rate - lag) / (lag_zero_rate - lag_full_rate);
}

double along_track_lag(const Pose2& ref, const Pose2& robot, double travel) {
  return travel * ((ref.x - robot.x) * std::cos(ref.theta) + (ref.y - robot.y) * std::sin(ref.theta));
}

ProgressClock::ProgressClock(const Reference& reference, const ControlSettings& settings, double start)
    : reference_(reference), settings_(settings), progress_(std::clamp(start, reference.start_time(), reference.end_time())) {}

double ProgressClock::next_stop_start(double t) const {
  for (const StopInterval& s : reference_.stops())
    if (s.t0 > t) return s.t0;
  return reference_.end_time();
}

ClockStatus ProgressClock::advance(double dt, const Pose2& robot, double speed) {
  const bool settled = speed < settings_.settle_speed;
  const double end = reference_.end_time();
  // Settling is waited for at most settle_timeout: pose noise must not hold a stop for ever.
  if (progress_ >= end) {
    held_ += dt;
    return settled || held_ > settings_.settle_timeout ? ClockStatus::Done : ClockStatus::Hold;
  }
  const ReferenceSample ref = reference_.at(progress_);
  if (ref.motion != Motion::Stopped) travel_ = ref.motion == Motion::Forward ? 1.0 : -1.0;
  lag_ = along_track_lag(ref.pose, robot, travel_);
  if (const StopInterval* stop = reference_.stop_at(progress_)) {
    // Plan time runs through a stop, but leaves it only once the robot stands still.
    double next = progress_ + dt;
    if (settled) settled_stop_ = stop->t0;
    const bool was_still = settled_stop_ == stop->t0;
    if (next >= stop->t1 && !was_still && held_ <= settings_.settle_timeout) {
      next = stop->t1;
      held_ += dt;
    } else if (next >= stop->t1) {
      held_ = 0.0;
    }
    progress_ = std::min(end, next);
    return ClockStatus::Hold;
  }
  const double rate = progress_rate(lag_, settings_.lag_full_rate, settings_.lag_zero_rate);
  double next = std::min(end, progress_ + dt * rate);
  ClockStatus status = rate < 1.0 ? ClockStatus::Waiting : ClockStatus::Ok;
  // Entering a stop (or the end) stops the wheels: first let a lagging robot close in.
  const double boundary = next_stop_start(progress_);
  if (next >= boundary && lag_ > settings_.lag_full_rate && !settled) {
    next = std::max(progress_, boundary - kBeforeStop);
    status = ClockStatus::Waiting;
  }
  progress_ = next;
  return status;
}

}  // namespace kerf::executor
