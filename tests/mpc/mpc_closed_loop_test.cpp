// Closed loop on the ideal model, in process: the test moves the robot itself (exact arcs,
// tests/mpc/reference_paths.hpp), the controller sees the true pose and its u[0] is applied
// for one step. Checks convergence onto a line, a circle (also one at exactly Rmin) and a
// retraced kerf, the blade's constraints on every command, and that pose noise does not
// make the commands chatter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "executor/mpc/mpc.hpp"
#include "tests/mpc/reference_paths.hpp"

namespace kerf::test::mpc {
namespace {

using executor::MpcConfig;
using executor::MpcController;
using executor::MpcStatus;

// Curvature within 1/Rmin up to this relative slack: the controller projects its commands
// exactly, so only rounding remains.
constexpr double kCurvatureSlack = 1e-6;
// The required accuracy once settled (mm), and how long the controller has to get there
// from 5 mm off (s): "within a few seconds"; at 26.6 mm/s, 4 s is about 106 mm of travel.
constexpr double kSettledMm = 0.5;
constexpr double kSettleS = 4.0;

struct LoopStats {
  double worst_after_settle = 0.0;  // mm of cross-track error after kSettleS
  int failed = 0;
};

// Records a test failure for each limit the command `u` breaks in motion `m`.
void expect_allowed(const WheelSpeeds& u, Motion m, const MpcConfig& c, double t) {
  const double v = 0.5 * (u.left + u.right);
  const double w = (u.right - u.left) / c.wheel_base;
  EXPECT_LE(std::abs(u.left), c.wheel_max) << "t " << t;
  EXPECT_LE(std::abs(u.right), c.wheel_max) << "t " << t;
  switch (m) {
    case Motion::Stopped:
      EXPECT_EQ(u.left, 0.0) << "t " << t;
      EXPECT_EQ(u.right, 0.0) << "t " << t;
      break;
    case Motion::Forward:
      EXPECT_GE(v, 0.0) << "backing up while cutting forward, t " << t;
      EXPECT_LE(std::abs(w), std::abs(v) / c.rmin * (1.0 + kCurvatureSlack)) << "t " << t;
      break;
    case Motion::Reverse:
      EXPECT_LE(v, 0.0) << "moving forward on a reverse step, t " << t;
      EXPECT_LE(std::abs(w), std::abs(v) / c.rmin * (1.0 + kCurvatureSlack)) << "t " << t;
      break;
  }
}

// Runs the loop for `duration` s from `start`; `cross_track` measures the error of a pose.
LoopStats run_loop(const Path& path, Pose2 start, double duration,
                   const std::function<double(const Pose2&)>& cross_track,
                   const MpcConfig& config = MpcConfig{}) {
  MpcController mpc(config);
  LoopStats stats;
  Pose2 pose = start;
  const int steps = static_cast<int>(std::lround(duration / config.step));
  for (int i = 0; i < steps; ++i) {
    const double t = i * config.step;
    const auto ref = horizon(path, t, config.horizon, config.step);
    const auto result = mpc.solve(pose, ref);
    EXPECT_EQ(result.u.size(), ref.size());
    if (result.status != MpcStatus::Solved) ++stats.failed;
    const WheelSpeeds u = result.status == MpcStatus::Solved ? result.u[0] : ref[0].ff;
    expect_allowed(u, ref[0].motion, config, t);
    pose = step_exact(pose, u, config.step, config.wheel_base);
    if (t + config.step >= kSettleS) {
      stats.worst_after_settle = std::max(stats.worst_after_settle, std::abs(cross_track(pose)));
    }
  }
  return stats;
}

TEST(MpcClosedLoop, ConvergesOntoALineFrom5mmOff) {
  for (double offset : {5.0, -5.0}) {
    const LoopStats s = run_loop(line_path(), {0.0, offset, 0.0}, 8.0,
                                 [](const Pose2& p) { return p.y; });
    EXPECT_EQ(s.failed, 0);
    EXPECT_LT(s.worst_after_settle, kSettledMm) << "offset " << offset;
  }
}

TEST(MpcClosedLoop, ConvergesOntoACircleOfRadius120From5mmOff) {
  constexpr double kRadius = 120.0;  // the paper's test circle
  // The paper's robot cut this circle, so its blade turned tighter than 120 mm; the
  // default 127 mm could not follow it at all. 90 mm leaves room to turn back after
  // correcting outwards from inside (see the next test for a tighter margin).
  MpcConfig config;
  config.rmin = 90.0;
  const Path path = circle_path(kRadius);
  for (double offset : {5.0, -5.0}) {
    const Pose2 start{kRadius + offset, 0.0, 0.5 * std::numbers::pi};
    const LoopStats s = run_loop(
        path, start, 10.0, [&](const Pose2& p) { return std::hypot(p.x, p.y) - kRadius; },
        config);
    EXPECT_EQ(s.failed, 0);
    EXPECT_LT(s.worst_after_settle, kSettledMm) << "offset " << offset;
  }
}

TEST(MpcClosedLoop, ConvergesFromInsideACircleCloseToRmin) {
  // Rmin 100 mm on a 120 mm circle: from 5 mm inside, the correction outwards overshoots,
  // because turning back is capped at 1/Rmin and a 1 s horizon sees too little of it;
  // it still settles, only later (about 5 s on the ideal model).
  constexpr double kRadius = 120.0;
  MpcConfig config;
  config.rmin = 100.0;
  const Pose2 start{kRadius - 5.0, 0.0, 0.5 * std::numbers::pi};
  MpcController mpc(config);
  Pose2 pose = start;
  double late_worst = 0.0;
  const Path path = circle_path(kRadius);
  for (int i = 0; i < 240; ++i) {  // 12 s
    const double t = i * config.step;
    const auto ref = horizon(path, t, config.horizon, config.step);
    const auto result = mpc.solve(pose, ref);
    ASSERT_EQ(result.status, MpcStatus::Solved) << "t " << t;
    expect_allowed(result.u[0], Motion::Forward, config, t);
    pose = step_exact(pose, result.u[0], config.step);
    if (t >= 8.0) late_worst = std::max(late_worst, std::abs(std::hypot(pose.x, pose.y) - kRadius));
  }
  EXPECT_LT(late_worst, kSettledMm);
}

TEST(MpcClosedLoop, FollowsACircleAtExactlyRmin) {
  // The planner's Dubins arcs turn at exactly Rmin: the feed-forward sits on the blade's
  // limit, so the bound is active at every step. Starting on the circle, the robot must stay
  // on it without ever turning tighter.
  const MpcConfig config;
  const Path path = circle_path(config.rmin);
  const LoopStats s =
      run_loop(path, path.pose(0.0), 10.0,
               [&](const Pose2& p) { return std::hypot(p.x, p.y) - config.rmin; }, config);
  EXPECT_EQ(s.failed, 0);
  EXPECT_LT(s.worst_after_settle, kSettledMm);
}

TEST(MpcClosedLoop, PoseNoiseDoesNotMakeTheCommandsChatter) {
  // kerf-sim's pose noise: 1 mm on x and y, 0.005 rad on the heading. With the default
  // weights the commands change by about 2 mm/s rms from one period to the next (both
  // wheels together) and the true cross-track error stays near 0.15 mm rms; without the
  // rate weight it is about 20 mm/s. The bounds leave room for other seeds.
  constexpr double kSigmaXyMm = 1.0, kSigmaTheta = 0.005;
  constexpr double kMaxChangeRmsMmS = 4.0, kMaxErrorRmsMm = 0.3;
  const MpcConfig config;
  MpcController mpc(config);
  const Path path = line_path();
  std::mt19937 rng(42u);
  std::normal_distribution<double> noise(0.0, 1.0);
  Pose2 pose{0.0, 0.0, 0.0};
  WheelSpeeds last = path.ff(0.0);
  double change2 = 0.0, error2 = 0.0;
  int counted = 0;
  for (int i = 0; i < 300; ++i) {  // 15 s
    const double t = i * config.step;
    const Pose2 seen{pose.x + kSigmaXyMm * noise(rng), pose.y + kSigmaXyMm * noise(rng),
                     pose.theta + kSigmaTheta * noise(rng)};
    const auto result = mpc.solve(seen, horizon(path, t, config.horizon, config.step));
    ASSERT_EQ(result.status, MpcStatus::Solved) << "t " << t;
    const WheelSpeeds u = result.u[0];
    pose = step_exact(pose, u, config.step);
    if (t >= kSettleS) {
      const double dl = u.left - last.left, dr = u.right - last.right;
      change2 += dl * dl + dr * dr;
      error2 += pose.y * pose.y;
      ++counted;
    }
    last = u;
  }
  EXPECT_LT(std::sqrt(change2 / counted), kMaxChangeRmsMmS);
  EXPECT_LT(std::sqrt(error2 / counted), kMaxErrorRmsMm);
}

TEST(MpcClosedLoop, TracksARetracedKerf) {
  // 3 s forward, 1 s stopped, 4 s backwards along the same line, from 2 mm off.
  const Path path = retrace_path(3.0, 1.0);
  const LoopStats s = run_loop(path, {0.0, 2.0, 0.0}, 8.0, [](const Pose2& p) { return p.y; });
  EXPECT_EQ(s.failed, 0);
  EXPECT_LT(s.worst_after_settle, kSettledMm);
}

TEST(MpcClosedLoop, ReversingEndsWhereTheKerfStarted) {
  const Path path = retrace_path(3.0, 1.0);
  MpcConfig config;
  MpcController mpc(config);
  Pose2 pose{0.0, 0.0, 0.0};
  double farthest = 0.0;
  for (int i = 0; i < 160; ++i) {  // 8 s
    const auto ref = horizon(path, i * config.step, config.horizon, config.step);
    const auto result = mpc.solve(pose, ref);
    ASSERT_EQ(result.status, MpcStatus::Solved) << "step " << i;
    pose = step_exact(pose, result.u[0], config.step);
    farthest = std::max(farthest, pose.x);
  }
  EXPECT_NEAR(farthest, 3.0 * kFeed, 2.0);  // it went out about 80 mm
  EXPECT_NEAR(pose.x, path.pose(8.0).x, 2.0);  // and came back with the reference
  EXPECT_NEAR(pose.theta, 0.0, 0.01);          // backwards, not turned round
}

}  // namespace
}  // namespace kerf::test::mpc
