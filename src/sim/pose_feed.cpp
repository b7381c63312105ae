#include "sim/pose_feed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kerf::sim {

namespace {

// A datagram line: "t x y theta quality\n" with 6, 4, 4, 6 decimals, well under this.
constexpr std::size_t kLineBytes = 128;
constexpr double kQuality = 1.0;  // the simulated capture always sees the robot

}  // namespace

PoseFeed::PoseFeed(const SimProfile& profile, double step_s, std::uint64_t seed)
    : step_(step_s),
      period_(std::max<std::int64_t>(1, std::llround(1.0 / (profile.pose_rate * step_s)))),
      latency_(std::llround(profile.pose_latency / step_s)),
      rng_(seed),
      sigma_xy_(profile.pose_sigma_xy),
      sigma_theta_(profile.pose_sigma_theta) {}

std::optional<std::string> PoseFeed::at_step(std::int64_t n, const Pose& truth,
                                             const FaultSchedule& faults) {
  history_.push_back(truth);
  while (static_cast<std::int64_t>(history_.size()) > latency_ + 1) history_.pop_front();
  if (n % period_ != 0 || n < latency_) return std::nullopt;
  const double t = static_cast<double>(n) * step_;
  if (faults.pose_stopped(t)) return std::nullopt;
  const Pose& seen = history_.front();
  // Draw all three even when a sigma is zero, so a seed gives the same noise for any sigma.
  const double dx = sigma_xy_ * unit_(rng_);
  const double dy = sigma_xy_ * unit_(rng_);
  const double dth = sigma_theta_ * unit_(rng_);
  char line[kLineBytes];
  std::snprintf(line, sizeof line, "%.6f %.4f %.4f %.6f %g\n",
                static_cast<double>(n - latency_) * step_, seen.x + faults.pose_shift_x(t) + dx,
                seen.y + dy, seen.theta + dth, kQuality);
  return std::string(line);
}

}  // namespace kerf::sim
