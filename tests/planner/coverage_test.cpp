// The coverage the planner reports is measured on the drawn curve, as `kerf check` measures it,
// not on the rounded model the planner steers by.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "planner/coverage.hpp"
#include "planner/curve.hpp"

using namespace kerf;

TEST(Coverage, IsMeasuredOnTheDrawnCurveNotItsFillets) {
  // A long edge with a reflex vertex turning 5.5 degrees (below the corner angle, so the model
  // rounds it by a fillet reaching up to 0.125 mm into waste), as the star of random seed 210.
  const double turn = -5.5 * std::numbers::pi / 180.0;
  const geometry::Point v{263.0, 0.0}, b{263.0 + 262.0 * std::cos(turn), 262.0 * std::sin(turn)};
  const geometry::Polyline ring{{0.0, 0.0}, v, b, {b.x, 300.0}, {0.0, 300.0}};
  planner::PlannerConfig cfg;
  const planner::Curve curve(ring, cfg.waste_tol, 0.5 * cfg.coverage_tol, cfg.corner_angle);
  // A path 0.2 mm into waste from the model: within tolerance of the model everywhere.
  planner::PathRun run;
  for (double s = 0.0; s <= 520.0; s += 0.05) {
    const double th = curve.heading_at(s);
    run.points.push_back({{curve.point_at(s) + 0.2 * geometry::Point{std::sin(th), -std::cos(th)}, th}, 0.0});
  }
  const planner::CoverageMask mask = planner::coverage_mask({run}, curve, cfg);
  auto covered_at = [&](double s) { return mask.covered[static_cast<size_t>(std::llround(s / mask.step))]; };
  EXPECT_TRUE(covered_at(100.0));   // straight: the model is the drawing
  EXPECT_FALSE(covered_at(263.0));  // the vertex itself is 0.2 + up to 0.125 mm away
  EXPECT_TRUE(covered_at(400.0));
}

// The bucket grid decides each sample as the distance to every segment of the path does:
// a wandering path (retraced in places, with repeated points) and a loop it crosses and
// grazes, at every sample of the loop, against the tolerance kerf measures coverage at.
TEST(Coverage, GridAnswersAsThePointSegmentDistances) {
  planner::PlannerConfig cfg;
  const double tol = 0.9 * cfg.coverage_tol;
  geometry::Polyline ring;
  for (int k = 0; k < 400; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 400.0;
    ring.push_back({60.0 * std::cos(t) * (1.0 + 0.1 * std::cos(5 * t)), 60.0 * std::sin(t) * (1.0 + 0.1 * std::cos(5 * t))});
  }
  const planner::Curve curve(ring, cfg.waste_tol, 0.5 * cfg.coverage_tol, cfg.corner_angle);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  planner::PathRun run;
  for (double s = 0.0; s < curve.length(); s += 1.0) {
    const geometry::Point p = curve.drawn_point_at(s) + geometry::Point{jitter(rng), jitter(rng)};
    run.points.push_back({{p, 0.0}, 0.0});
    if (s > 100.0 && s < 101.0) run.points.push_back({{p, 0.0}, 0.0});  // a repeated point
  }
  for (size_t i = run.points.size() / 2; i-- > run.points.size() / 3;) run.points.push_back(run.points[i]);
  const planner::CoverageMask mask = planner::coverage_mask({run}, curve, cfg);
  std::vector<geometry::Point> path;
  for (const auto& p : run.points) path.push_back(p.pose.p);
  std::vector<bool> brute(mask.at.size(), false);
  for (size_t k : planner::near_polyline(mask.at, path, tol)) brute[k] = true;
  size_t covered = 0;
  for (size_t k = 0; k < brute.size(); ++k) {
    EXPECT_EQ(mask.covered[k], brute[k]) << "sample " << k;
    covered += brute[k];
  }
  // Both answers occur, so the comparison means something.
  EXPECT_GT(covered, brute.size() / 4);
  EXPECT_LT(covered, brute.size() * 3 / 4);
}

// The coverage samples walk the edges once; each must be the point drawn_point_at gives, on
// a ring with repeated vertices (zero-length edges) and samples landing on vertices.
TEST(Coverage, SamplesWalkTheEdgesToTheSamePoints) {
  const geometry::Polyline ring{{0, 0}, {10, 0}, {10, 0}, {10, 10}, {4, 10}, {4, 10}, {4, 10}, {0, 6}};
  planner::PlannerConfig cfg;
  const planner::Curve curve(ring, cfg.waste_tol, 0.5 * cfg.coverage_tol, cfg.corner_angle);
  for (const size_t m : {16u, 17u, 250u, 1001u}) {
    const double step = curve.length() / static_cast<double>(m);
    const std::vector<geometry::Point> pts = curve.drawn_points(step, m);
    ASSERT_EQ(pts.size(), m);
    for (size_t k = 0; k < m; ++k) {
      const geometry::Point want = curve.drawn_point_at(step * static_cast<double>(k));
      EXPECT_EQ(pts[k].x, want.x) << "m " << m << " k " << k;
      EXPECT_EQ(pts[k].y, want.y) << "m " << m << " k " << k;
    }
  }
  // Past the end, as drawn_point_at wraps it.
  const std::vector<geometry::Point> twice = curve.drawn_points(curve.length() / 8.0, 20);
  EXPECT_EQ(twice[17].x, curve.drawn_point_at(17.0 * curve.length() / 8.0).x);
  EXPECT_EQ(twice[17].y, curve.drawn_point_at(17.0 * curve.length() / 8.0).y);
}
