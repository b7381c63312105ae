// Projection of a pair of wheel speeds onto what the blade allows in one step's motion.
//
// Ipopt's iterates satisfy the bounds and the linear blade constraints only to its
// tolerances; the controller projects what it returns so that the contract holds exactly:
// Forward: v >= 0 and |r - l| <= c (r + l), c = d / (2 Rmin); Reverse: v <= 0 and
// |r - l| <= -c (r + l); Stopped: both zero; and |l|, |r| <= wheel_max.
// It does NOT look for the nearest feasible point in any cost's metric: it clamps v, then the
// half difference, then scales both wheels down together (which keeps the curvature).
#pragma once

#include <algorithm>
#include <cmath>

#include "executor/mpc/mpc.hpp"

namespace kerf::executor::mpc_detail {

inline WheelSpeeds project_wheels(WheelSpeeds u, Motion motion, double c, double wheel_max) {
  if (motion == Motion::Stopped) return {0.0, 0.0};
  double v = 0.5 * (u.left + u.right);
  double half_diff = 0.5 * (u.right - u.left);
  v = motion == Motion::Forward ? std::max(v, 0.0) : std::min(v, 0.0);
  const double limit = c * std::abs(v);
  half_diff = std::clamp(half_diff, -limit, limit);
  WheelSpeeds out{v - half_diff, v + half_diff};
  const double largest = std::max(std::abs(out.left), std::abs(out.right));
  if (largest > wheel_max) {
    const double scale = wheel_max / largest;
    out.left *= scale;
    out.right *= scale;
  }
  return out;
}

}  // namespace kerf::executor::mpc_detail
