// The motion-capture feed of the simulated robot: which pose to publish at each step, with
// the capture's latency and Gaussian noise, as one `t x y theta quality\n` line
// (docs/executor.md, Pose feed). Does NOT send anything (UdpSender does) or keep real time.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <string>

#include "sim/faults.hpp"
#include "sim/robot.hpp"
#include "sim/sim_profile.hpp"

namespace kerf::sim {

// Usage: construct with the profile, the step (s) and a seed; at every step n call
// at_step(n, true pose at step n, faults); it returns the line to publish, if any: every
// 1/rate s, the true pose of `latency` earlier (stamped with that time), x and y plus
// N(0, sigma_xy), theta plus N(0, sigma_theta), quality 1. Nothing while a pose-stop is in
// effect or before the first `latency` has passed; a pose-jump shifts x.
class PoseFeed {
 public:
  PoseFeed(const SimProfile& profile, double step_s, std::uint64_t seed);

  std::optional<std::string> at_step(std::int64_t n, const Pose& truth, const FaultSchedule& faults);

  std::int64_t period_steps() const { return period_; }
  std::int64_t latency_steps() const { return latency_; }

 private:
  double step_;
  std::int64_t period_, latency_;  // in steps
  std::deque<Pose> history_;       // the last latency_ + 1 true poses
  std::mt19937_64 rng_;
  double sigma_xy_, sigma_theta_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace kerf::sim
