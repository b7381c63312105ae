// The unreachable stretches are explained on several threads, each probing its own fork of the
// waste map (planner/unreachable.hpp): the stretches, reasons and remedies must be those of
// one thread, whatever the count, including more threads than stretches.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/outline.hpp"
#include "planner/section_planner.hpp"

namespace kerf::test {
namespace {

// A plate with a row of small round holes (no room to turn in: each is unreachable, with a
// remedy searched round it) and a narrow slot, so the stretches differ in kind.
geometry::Outline plate_with_small_holes() {
  std::vector<geometry::SourceLoop> loops;
  loops.push_back({{{0, 0}, {300, 0}, {300, 120}, {150, 120}, {150, 60}, {146, 60}, {146, 120}, {0, 120}}, "plate"});
  for (int k = 0; k < 9; ++k) {
    geometry::Polyline hole;
    for (int i = 0; i < 24; ++i) {
      const double t = 2.0 * std::numbers::pi * i / 24.0;
      hole.push_back({20.0 + 13.0 * k + 3.0 * std::cos(t), 30.0 + 3.0 * std::sin(t)});
    }
    loops.push_back({hole, "hole " + std::to_string(k)});
  }
  return geometry::build_outline(loops, {});
}

planner::Plan plan_on(unsigned threads, const geometry::Outline& drawing) {
  planner::PlannerConfig cfg;
  cfg.rmin = 20.0;
  cfg.threads = threads;
  return planner::SectionPlanner(cfg).solve(drawing);
}

void expect_same(const planner::Unreachable& a, const planner::Unreachable& b, size_t i) {
  EXPECT_EQ(a.loop, b.loop) << i;
  EXPECT_EQ(a.s0, b.s0) << i;
  EXPECT_EQ(a.s1, b.s1) << i;
  EXPECT_EQ(a.reason, b.reason) << i;
  EXPECT_EQ(a.pilot_hole.has_value(), b.pilot_hole.has_value()) << i;
  if (a.pilot_hole && b.pilot_hole) {
    EXPECT_EQ(a.pilot_hole->x, b.pilot_hole->x) << i;
    EXPECT_EQ(a.pilot_hole->y, b.pilot_hole->y) << i;
  }
  ASSERT_EQ(a.relief_cut.size(), b.relief_cut.size()) << i;
  for (size_t k = 0; k < a.relief_cut.size(); ++k) {
    EXPECT_EQ(a.relief_cut[k].x, b.relief_cut[k].x) << i;
    EXPECT_EQ(a.relief_cut[k].y, b.relief_cut[k].y) << i;
  }
  EXPECT_EQ(a.points.size(), b.points.size()) << i;
}

TEST(Unreachable, ExplainedOnAnyNumberOfThreadsAsOnOne) {
  const geometry::Outline drawing = plate_with_small_holes();
  const planner::Plan one = plan_on(1, drawing);
  ASSERT_GE(one.unreachable.size(), 9u);  // every hole at least
  size_t with_remedy = 0;
  for (const planner::Unreachable& u : one.unreachable) with_remedy += u.pilot_hole.has_value();
  EXPECT_GT(with_remedy, 0u);  // the remedy search ran and found something
  for (const unsigned threads : {2u, 3u, 64u}) {
    const planner::Plan many = plan_on(threads, drawing);
    ASSERT_EQ(many.unreachable.size(), one.unreachable.size()) << threads << " threads";
    for (size_t i = 0; i < one.unreachable.size(); ++i) expect_same(one.unreachable[i], many.unreachable[i], i);
  }
}

}  // namespace
}  // namespace kerf::test
