// The condensed cost's gradient and exact Hessian against central finite differences at
// random points (random start, reference, feed-forward, previous command, weights and
// inputs, in wheel speeds and in the controller's blade coordinates), and its rollout
// against the RK4 closed form applied step by step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "executor/mpc/blade_coordinates.hpp"
#include "executor/mpc/condensed_cost.hpp"

namespace kerf::executor::mpc_detail {
namespace {

// Central differences of a smooth function at step e have error O(e^2 f''') + O(eps f / e);
// with e = 1e-4 (mm/s) and values of order 1e2..1e4, agreement to 1e-5 relative to the
// largest entry is well inside both and far tighter than any plausible mistake.
constexpr double kFdStep = 1e-4;
constexpr double kFdRelative = 1e-5;

struct RandomProblem {
  StateXyt start;
  std::vector<ReferenceStep> ref;
  std::vector<double> u;
  WheelSpeeds previous;
};

RandomProblem make_problem(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> pos(-50.0, 50.0), ang(-3.0, 3.0), speed(-80.0, 80.0);
  RandomProblem p;
  p.start = {pos(rng), pos(rng), ang(rng)};
  for (int k = 0; k < n; ++k) {
    ReferenceStep r;
    r.pose = {pos(rng), pos(rng), ang(rng)};
    r.ff = {speed(rng), speed(rng)};
    p.ref.push_back(r);
    p.u.push_back(speed(rng));
    p.u.push_back(speed(rng));
  }
  p.previous = {speed(rng), speed(rng)};
  return p;
}

MpcWeights random_weights(std::mt19937& rng) {
  std::uniform_real_distribution<double> w(0.1, 3.0);
  MpcWeights m;
  m.cross_track = w(rng);
  m.along_track = w(rng);
  m.heading = 1e3 * w(rng);
  m.input = 1e-3 * w(rng);
  m.rate = 0.1 * w(rng);
  return m;
}

// Even trials in wheel speeds, odd ones in blade coordinates for a random Rmin.
Eigen::Matrix2d random_map(std::mt19937& rng, int trial) {
  if (trial % 2 == 0) return Eigen::Matrix2d::Identity();
  std::uniform_real_distribution<double> rmin(60.0, 400.0);
  return BladeCoordinates{258.0 / (2.0 * rmin(rng))}.to_wheels();
}

class MpcDerivatives : public ::testing::TestWithParam<int> {};

TEST_P(MpcDerivatives, GradientMatchesFiniteDifferences) {
  const int n = GetParam();
  std::mt19937 rng(1234u + static_cast<unsigned>(n));
  for (int trial = 0; trial < 5; ++trial) {
    RandomProblem p = make_problem(rng, n);
    CondensedCost cost(n, 0.05, 258.0, random_weights(rng), random_map(rng, trial));
    cost.set_problem(p.start, p.ref, p.previous);
    std::vector<double> grad(p.u.size());
    cost.gradient(p.u.data(), grad.data());
    double scale = 0.0;
    for (double g : grad) scale = std::max(scale, std::abs(g));
    for (std::size_t i = 0; i < p.u.size(); ++i) {
      std::vector<double> up = p.u, um = p.u;
      up[i] += kFdStep;
      um[i] -= kFdStep;
      const double fd = (cost.value(up.data()) - cost.value(um.data())) / (2.0 * kFdStep);
      EXPECT_NEAR(grad[i], fd, kFdRelative * scale) << "variable " << i << " trial " << trial;
    }
  }
}

TEST_P(MpcDerivatives, HessianMatchesFiniteDifferencesOfTheGradient) {
  const int n = GetParam();
  std::mt19937 rng(99u + static_cast<unsigned>(n));
  for (int trial = 0; trial < 5; ++trial) {
    RandomProblem p = make_problem(rng, n);
    CondensedCost cost(n, 0.05, 258.0, random_weights(rng), random_map(rng, trial));
    cost.set_problem(p.start, p.ref, p.previous);
    const int nv = cost.variables();
    std::vector<double> h(static_cast<std::size_t>(cost.hessian_entries()));
    std::vector<int> rows(h.size()), cols(h.size());
    cost.hessian_structure(rows.data(), cols.data());
    const double obj_factor = 0.7;  // Ipopt scales the objective's Hessian
    cost.hessian(p.u.data(), obj_factor, h.data());
    double scale = 0.0;
    for (double v : h) scale = std::max(scale, std::abs(v));

    std::vector<std::vector<double>> fd(static_cast<std::size_t>(nv));
    for (int j = 0; j < nv; ++j) {
      std::vector<double> up = p.u, um = p.u, gp(p.u.size()), gm(p.u.size());
      up[static_cast<std::size_t>(j)] += kFdStep;
      um[static_cast<std::size_t>(j)] -= kFdStep;
      cost.gradient(up.data(), gp.data());
      cost.gradient(um.data(), gm.data());
      for (std::size_t i = 0; i < gp.size(); ++i) {
        fd[static_cast<std::size_t>(j)].push_back(obj_factor * (gp[i] - gm[i]) / (2.0 * kFdStep));
      }
    }
    for (std::size_t e = 0; e < h.size(); ++e) {
      const auto i = static_cast<std::size_t>(rows[e]), j = static_cast<std::size_t>(cols[e]);
      ASSERT_GE(i, j) << "the structure is the lower triangle";
      EXPECT_NEAR(h[e], fd[j][i], kFdRelative * scale) << "entry (" << i << ", " << j << ")";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(MpcHorizons, MpcDerivatives, ::testing::Values(1, 3, 20));

TEST(MpcBladeCoordinates, RoundTripAndLimits) {
  const BladeCoordinates blade{258.0 / (2.0 * 127.0)};
  const WheelSpeeds u{12.5, -3.0};
  const Eigen::Vector2d ab = blade.from_wheels(u);
  const WheelSpeeds back = blade.wheels(ab[0], ab[1]);
  EXPECT_NEAR(back.left, u.left, 1e-12);
  EXPECT_NEAR(back.right, u.right, 1e-12);
  const Eigen::Vector2d mapped = blade.to_wheels() * ab;
  EXPECT_NEAR(mapped[0], u.left, 1e-12);
  EXPECT_NEAR(mapped[1], u.right, 1e-12);
  // a = 0 is a left turn of radius Rmin, b = 0 a right one.
  const WheelSpeeds left = blade.wheels(0.0, 40.0), right = blade.wheels(40.0, 0.0);
  const auto radius = [](const WheelSpeeds& w) {
    return 0.5 * (w.left + w.right) / ((w.right - w.left) / 258.0);
  };
  EXPECT_NEAR(radius(left), 127.0, 1e-9);
  EXPECT_NEAR(radius(right), -127.0, 1e-9);
  // Every corner of the box is within the wheel bounds, and one of them reaches it.
  const double a = blade.box_limit(500.0);
  double largest = 0.0;
  for (double sa : {-a, 0.0, a}) {
    for (double sb : {-a, 0.0, a}) {
      if (sa * sb < 0.0) continue;  // mixed signs are not a motion the box allows
      const WheelSpeeds w = blade.wheels(sa, sb);
      largest = std::max({largest, std::abs(w.left), std::abs(w.right)});
    }
  }
  EXPECT_NEAR(largest, 500.0, 1e-9);
}

TEST(MpcCondensedCost, RolloutIsTheRk4StepRepeated) {
  std::mt19937 rng(7u);
  RandomProblem p = make_problem(rng, 10);
  CondensedCost cost(10, 0.05, 258.0, MpcWeights{});
  cost.set_problem(p.start, p.ref);
  const std::vector<StateXyt> states = cost.rollout(p.u.data());
  StateXyt s = p.start;
  for (std::size_t k = 0; k < states.size(); ++k) {
    s = rk4_step(s, p.u[2 * k], p.u[2 * k + 1], 0.05, 258.0);
    EXPECT_DOUBLE_EQ(states[k].x, s.x);
    EXPECT_DOUBLE_EQ(states[k].y, s.y);
    EXPECT_DOUBLE_EQ(states[k].theta, s.theta);
  }
}

TEST(MpcCondensedCost, ZeroAtAnExactlyTrackedReference) {
  // A reference made by the model itself, with the feed-forward equal to the inputs.
  const int n = 8;
  std::vector<double> u;
  std::vector<ReferenceStep> ref;
  StateXyt s{10.0, -5.0, 0.3};
  const StateXyt start = s;
  for (int k = 0; k < n; ++k) {
    const double l = 20.0 + k, r = 30.0 - k;
    s = rk4_step(s, l, r, 0.05, 258.0);
    ref.push_back({{s.x, s.y, s.theta}, {l, r}, Motion::Forward});
    u.push_back(l);
    u.push_back(r);
  }
  MpcWeights weights;
  weights.rate = 0.0;  // the inputs change from step to step
  CondensedCost cost(n, 0.05, 258.0, weights);
  cost.set_problem(start, ref);
  EXPECT_NEAR(cost.value(u.data()), 0.0, 1e-18);
  u[3] += 1.0;
  EXPECT_GT(cost.value(u.data()), 0.0);
}

}  // namespace
}  // namespace kerf::executor::mpc_detail
