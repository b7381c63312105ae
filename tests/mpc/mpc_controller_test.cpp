// MpcController's contract apart from closed-loop tracking: warm starts, bad input, stopped
// steps, whole turns of heading, and the mapping of its output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "executor/mpc/mpc.hpp"
#include "tests/mpc/reference_paths.hpp"

namespace kerf::test::mpc {
namespace {

using executor::MpcConfig;
using executor::MpcController;
using executor::MpcStatus;

TEST(MpcController, AWarmStartTakesNoMoreIterationsThanTheColdOne) {
  MpcConfig config;
  config.max_iterations = 100;  // let both solves converge rather than hit the cap
  MpcController mpc(config);
  const MpcConfig& c = mpc.config();
  const auto ref = horizon(circle_path(150.0), 0.0, c.horizon, c.step);
  const Pose2 start{153.0, 1.0, 0.5 * std::numbers::pi + 0.02};
  const auto cold = mpc.solve(start, ref);
  const auto warm = mpc.solve(start, ref);
  ASSERT_EQ(cold.status, MpcStatus::Solved);
  ASSERT_EQ(warm.status, MpcStatus::Solved);
  EXPECT_GT(cold.iterations, 0);
  EXPECT_LT(cold.iterations, config.max_iterations);
  EXPECT_LE(warm.iterations, cold.iterations);
  std::printf("iterations: cold %d, warm %d\n", cold.iterations, warm.iterations);
  // reset() forgets the previous solution: the next solve is cold again.
  mpc.reset();
  const auto again = mpc.solve(start, ref);
  EXPECT_EQ(again.iterations, cold.iterations);
  EXPECT_NEAR(again.u[0].left, cold.u[0].left, 1e-9);
  EXPECT_NEAR(again.u[0].right, cold.u[0].right, 1e-9);
}

// A first solve at rest on a stop is optimal at its start and takes no iteration; the solve
// after it must not reuse a factorisation that was never made (every solve of a run that
// began on a stop once failed with Ipopt's INVALID_WARMSTART).
TEST(MpcController, SolvesAfterAFirstSolveThatTookNoIteration) {
  MpcController mpc(MpcConfig{});
  const MpcConfig& c = mpc.config();
  const auto at_rest = horizon(retrace_path(0.0, 10.0), 0.0, c.horizon, c.step);
  const auto first = mpc.solve({0.0, 0.0, 0.0}, at_rest);
  ASSERT_EQ(first.status, MpcStatus::Solved);
  EXPECT_EQ(first.iterations, 0);
  const auto moving = horizon(line_path(), 0.0, c.horizon, c.step);
  for (int i = 0; i < 3; ++i) {
    const auto next = mpc.solve({0.0, 2.0, 0.0}, moving);
    ASSERT_EQ(next.status, MpcStatus::Solved) << i;
    EXPECT_GT(next.iterations, 0) << i;
  }
}

TEST(MpcController, AWrongHorizonLengthThrows) {
  MpcController mpc(MpcConfig{});
  const MpcConfig& c = mpc.config();
  const auto shorter = horizon(line_path(), 0.0, c.horizon - 1, c.step);
  EXPECT_THROW(mpc.solve({}, shorter), std::invalid_argument);
  const auto longer = horizon(line_path(), 0.0, c.horizon + 1, c.step);
  EXPECT_THROW(mpc.solve({}, longer), std::invalid_argument);
  EXPECT_THROW(mpc.solve({}, {}), std::invalid_argument);
}

TEST(MpcController, NonFiniteInputThrows) {
  MpcController mpc(MpcConfig{});
  const MpcConfig& c = mpc.config();
  auto ref = horizon(line_path(), 0.0, c.horizon, c.step);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(mpc.solve({nan, 0.0, 0.0}, ref), std::invalid_argument);
  ref[3].ff.left = std::numeric_limits<double>::infinity();
  EXPECT_THROW(mpc.solve({}, ref), std::invalid_argument);
}

TEST(MpcController, BadConfigurationThrows) {
  const auto with = [](auto change) {
    MpcConfig c;
    change(c);
    return c;
  };
  EXPECT_THROW(MpcController(with([](MpcConfig& c) { c.horizon = 0; })), std::invalid_argument);
  EXPECT_THROW(MpcController(with([](MpcConfig& c) { c.step = 0.0; })), std::invalid_argument);
  EXPECT_THROW(MpcController(with([](MpcConfig& c) { c.rmin = -1.0; })), std::invalid_argument);
  EXPECT_THROW(MpcController(with([](MpcConfig& c) { c.wheel_base = 0.0; })),
               std::invalid_argument);
  EXPECT_THROW(MpcController(with([](MpcConfig& c) { c.wheel_max = 0.0; })),
               std::invalid_argument);
  EXPECT_THROW(MpcController(with([](MpcConfig& c) { c.weights.input = -1.0; })),
               std::invalid_argument);
  EXPECT_THROW(MpcController(with([](MpcConfig& c) { c.weights.rate = -1.0; })),
               std::invalid_argument);
  EXPECT_THROW(MpcController(with([](MpcConfig& c) { c.max_iterations = 0; })),
               std::invalid_argument);
}

TEST(MpcController, StoppedStepsAreExactlyZeroAndTheRestObeysTheirMotion) {
  MpcController mpc(MpcConfig{});
  const MpcConfig& c = mpc.config();
  // The horizon straddles the forward end, the stop and the start of the reverse.
  const Path path = retrace_path(0.4, 0.3);
  const auto ref = horizon(path, 0.0, c.horizon, c.step);
  const auto result = mpc.solve({0.0, 1.0, 0.0}, ref);
  ASSERT_EQ(result.status, MpcStatus::Solved);
  ASSERT_EQ(result.u.size(), ref.size());
  int stopped = 0, reverse = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const double v = 0.5 * (result.u[k].left + result.u[k].right);
    switch (ref[k].motion) {
      case Motion::Stopped:
        ++stopped;
        EXPECT_EQ(result.u[k].left, 0.0) << k;
        EXPECT_EQ(result.u[k].right, 0.0) << k;
        break;
      case Motion::Forward: EXPECT_GE(v, 0.0) << k; break;
      case Motion::Reverse:
        ++reverse;
        EXPECT_LE(v, 0.0) << k;
        break;
    }
  }
  EXPECT_GT(stopped, 0);
  EXPECT_GT(reverse, 0);
}

TEST(MpcController, WholeTurnsOfHeadingChangeNothing) {
  const MpcConfig c;
  const auto ref = horizon(circle_path(200.0), 0.0, c.horizon, c.step);
  const Pose2 start{202.0, -1.0, 0.5 * std::numbers::pi - 0.03};
  MpcController a(c), b(c);
  const auto ra = a.solve(start, ref);
  const auto rb = b.solve({start.x, start.y, start.theta + 4.0 * std::numbers::pi}, ref);
  ASSERT_EQ(ra.status, MpcStatus::Solved);
  ASSERT_EQ(rb.status, MpcStatus::Solved);
  EXPECT_NEAR(ra.u[0].left, rb.u[0].left, 1e-6);
  EXPECT_NEAR(ra.u[0].right, rb.u[0].right, 1e-6);
}

TEST(MpcController, OnTheReferenceItReturnsTheFeedForward) {
  MpcController mpc(MpcConfig{});
  const MpcConfig& c = mpc.config();
  const Path path = circle_path(300.0);
  const auto ref = horizon(path, 0.0, c.horizon, c.step);
  // RK4 and the exact arc differ by far less than this over one step at these speeds.
  constexpr double kOnReferenceMmS = 0.05;
  const auto result = mpc.solve(path.pose(0.0), ref);
  ASSERT_EQ(result.status, MpcStatus::Solved);
  EXPECT_NEAR(result.u[0].left, ref[0].ff.left, kOnReferenceMmS);
  EXPECT_NEAR(result.u[0].right, ref[0].ff.right, kOnReferenceMmS);
  EXPECT_GE(result.solve_ms, 0.0);
}

}  // namespace
}  // namespace kerf::test::mpc
