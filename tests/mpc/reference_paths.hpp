// Reference paths for the MPC tests and benchmark: a straight line, a circle, and a straight
// kerf cut forward and then retraced backwards, each at a constant feed; and an exact
// integrator of the differential-drive model (an arc per step), independent of the
// controller's RK4 prediction.
//
// How to use it: make a Path, then horizon(path, t, N, step) gives the N reference steps the
// controller wants at time t; step_exact() moves the ideal robot by one held input.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "executor/mpc/mpc.hpp"

namespace kerf::test::mpc {

using executor::Motion;
using executor::Pose2;
using executor::ReferenceStep;
using executor::WheelSpeeds;

// The feed rate of the paper's cuts (mm/s).
inline constexpr double kFeed = 26.6;
// The paper robot's wheel base (mm), also MpcConfig's default.
inline constexpr double kWheelBase = 258.0;

struct Path {
  std::function<Pose2(double)> pose;            // reference pose at time t
  std::function<WheelSpeeds(double)> ff;        // feed-forward over [t, t + step]
  std::function<Motion(double)> motion;         // motion over [t, t + step]
};

inline WheelSpeeds wheels(double v, double w) {
  return {v - 0.5 * kWheelBase * w, v + 0.5 * kWheelBase * w};
}

// Along +x from the origin.
inline Path line_path(double feed = kFeed) {
  return {[feed](double t) { return Pose2{feed * t, 0.0, 0.0}; },
          [feed](double) { return wheels(feed, 0.0); },
          [](double) { return Motion::Forward; }};
}

// Counter-clockwise about the origin, starting at (radius, 0) heading +y.
inline Path circle_path(double radius, double feed = kFeed) {
  return {[=](double t) {
            const double a = feed * t / radius;
            return Pose2{radius * std::cos(a), radius * std::sin(a), a + 0.5 * std::numbers::pi};
          },
          [=](double) { return wheels(feed, feed / radius); },
          [](double) { return Motion::Forward; }};
}

// Forward along +x for `forward_s`, stopped for `stop_s`, then backwards along the same line.
inline Path retrace_path(double forward_s, double stop_s, double feed = kFeed) {
  const double turn = forward_s + stop_s;
  auto x = [=](double t) {
    if (t <= forward_s) return feed * t;
    if (t <= turn) return feed * forward_s;
    return feed * forward_s - feed * (t - turn);
  };
  auto motion = [=](double t) {
    if (t < forward_s - 1e-9) return Motion::Forward;
    if (t < turn - 1e-9) return Motion::Stopped;
    return Motion::Reverse;
  };
  return {[=](double t) { return Pose2{x(t), 0.0, 0.0}; },
          [=](double t) {
            switch (motion(t)) {
              case Motion::Forward: return wheels(feed, 0.0);
              case Motion::Stopped: return wheels(0.0, 0.0);
              case Motion::Reverse: break;
            }
            return wheels(-feed, 0.0);
          },
          motion};
}

inline std::vector<ReferenceStep> horizon(const Path& path, double t, int n, double step) {
  std::vector<ReferenceStep> ref(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double tk = t + k * step;
    ref[static_cast<std::size_t>(k)] = {path.pose(tk + step), path.ff(tk), path.motion(tk)};
  }
  return ref;
}

// The exact motion under wheel speeds held for `dt`: an arc (or a straight line).
inline Pose2 step_exact(const Pose2& p, const WheelSpeeds& u, double dt,
                        double wheel_base = kWheelBase) {
  const double v = 0.5 * (u.left + u.right);
  const double w = (u.right - u.left) / wheel_base;
  const double th = p.theta + w * dt;
  // Below this turn per step the arc formula loses digits; the chord is then exact enough.
  constexpr double kStraight = 1e-9;
  if (std::abs(w * dt) < kStraight) {
    const double mid = p.theta + 0.5 * w * dt;
    return {p.x + v * dt * std::cos(mid), p.y + v * dt * std::sin(mid), th};
  }
  return {p.x + v / w * (std::sin(th) - std::sin(p.theta)),
          p.y - v / w * (std::cos(th) - std::cos(p.theta)), th};
}

}  // namespace kerf::test::mpc
