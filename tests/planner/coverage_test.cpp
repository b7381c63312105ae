// The coverage the planner reports is measured on the drawn curve, as `kerf check` measures it,
// not on the rounded model the planner steers by.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
