#include "executor/wheel_observer.hpp"

#include <cmath>
#include <cstdlib>

#include "executor/motion_estimate.hpp"

namespace kerf::executor {

namespace {
// Poses needed in a window for a fit worth having (10 at a 100 Hz feed over 0.1 s).
constexpr size_t kMinPoses = 10;
// Commands kept: a few windows' worth.
constexpr double kKeepSeconds = 5.0;
int sign(int v) { return (v > 0) - (v < 0); }
}  // namespace

void WheelObserver::record(double t, int left, int right, bool steady) {
  const bool moving = std::abs(left) >= s_.dead_band && std::abs(right) >= s_.dead_band;
  // Before the first command the wheels stood still: starting them is a pause like a stop's
  // end (a motor may start the other way from how it last turned, and pause for it). Seen on
  // the 40 mm circle: a measurement from the first second of the run, inner wheel still
  // paused, set the right gain 20 % low, and the estimate's outlier gate then refused every
  // true measurement (8 mm cross-track instead of 1). Pinned by
  // RunWheelObserver.AStartFromRestIsAPause.
  const Sent prev = sent_.empty() ? Sent{t, 0, 0, false} : sent_.back();
  if (sign(prev.left) != sign(left) || sign(prev.right) != sign(right)) steady = false;
  if (!steady || !moving) last_unsteady_ = t;
  sent_.push_back({t, left, right, steady && moving});
  while (!sent_.empty() && sent_.front().t < t - kKeepSeconds) sent_.pop_front();
}

std::optional<WheelObservation> WheelObserver::observe(double now, std::span<const PoseSample> poses) {
  const double from = now - s_.window - s_.delay, to = now - s_.delay;
  if (from - s_.quiet_after_pause < last_unsteady_) return std::nullopt;
  double sum_l = 0, sum_r = 0;
  int n = 0;
  for (const Sent& c : sent_) {
    if (c.t < from || c.t > to) continue;
    if (!c.steady) return std::nullopt;
    sum_l += c.left;
    sum_r += c.right;
    ++n;
  }
  if (n == 0) return std::nullopt;
  std::vector<PoseSample> window;
  for (const PoseSample& p : poses)
    if (p.arrival >= now - s_.window) window.push_back(p);
  if (window.size() < kMinPoses) return std::nullopt;
  const std::optional<MotionFit> fit = fit_motion(window);
  const std::optional<TimedPose> mean = mean_pose(window, 0.0);
  if (!fit || !mean) return std::nullopt;
  const double v = fit->vx * std::cos(mean->pose.theta) + fit->vy * std::sin(mean->pose.theta);
  const double half = 0.5 * fit->omega * s_.wheel_base;
  return WheelObservation{sum_l / n, v - half, sum_r / n, v + half};
}

}  // namespace kerf::executor
