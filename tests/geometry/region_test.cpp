// Loops resolved into the region a drawing shows (geometry/region.hpp): tiny self-crossings
// snapped, crossing line art united, fill rules, and points where the region touches itself.
#include "geometry/region.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/outline.hpp"
#include "geometry/ring.hpp"
#include "tests/support/rect.hpp"

using namespace kerf::geometry;
using kerf::test::rect;

namespace {

double filled_area(const Outline& o) {
  double a = 0;
  for (const Loop& l : o.loops) a += signed_area(l.points);  // holes are clockwise
  return a;
}

Outline region(std::vector<SourceLoop> loops, LoopMode mode = LoopMode::Region) {
  Resolution r = resolve_loops(std::move(loops), mode, {});
  return build_outline(std::move(r.loops), {});
}

}  // namespace

TEST(Region, UntouchedLoopsComeBackUnchanged) {
  std::vector<SourceLoop> loops{{rect(0, 0, 100, 50), "plate"}, {rect(10, 10, 20, 20, false), "hole"}};
  const Resolution r = resolve_loops(loops, LoopMode::Region, {});
  ASSERT_EQ(r.loops.size(), 2u);
  EXPECT_EQ(r.loops[0].points, loops[0].points);
  EXPECT_EQ(r.loops[1].points, loops[1].points);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_FALSE(r.loops_meet);  // so build_outline may skip its crossing check
}

TEST(Region, SaysWhenLoopsMeetSoTheCrossingCheckRuns) {
  // Crossing squares kept as drawn: they meet, and build_outline still finds the crossing.
  Resolution crossing = resolve_loops({{rect(0, 0, 10, 10), "a"}, {rect(5, 5, 15, 15), "b"}}, LoopMode::AsDrawn, {});
  EXPECT_TRUE(crossing.loops_meet);
  EXPECT_THROW(build_outline(std::move(crossing.loops), {}), GeometryError);
  // A filled square with a filled square inside (the same element, nonzero): the region is
  // the outer square alone, which meets nothing.
  std::vector<SourceLoop> filled{{rect(0, 0, 10, 10), "outer", Fill::NonZero, 0}, {rect(2, 2, 4, 4), "inner", Fill::NonZero, 0}};
  const Resolution r = resolve_loops(filled, LoopMode::Region, {});
  EXPECT_FALSE(r.loops_meet);
  ASSERT_EQ(r.loops.size(), 1u);
  EXPECT_EQ(r.loops[0].origin, "outer");
}

TEST(Region, OverlappingRectanglesUnite) {
  // An L of two overlapping bars plus a third crossing both: one part of area 100*20 +
  // 20*80 + (the third bar's part outside the others).
  const Outline o = region({{rect(0, 0, 100, 20), "a"}, {rect(0, 0, 20, 100), "b"},
                            {rect(10, 10, 60, 60), "c"}});
  ASSERT_EQ(o.parts.size(), 1u);
  EXPECT_EQ(o.loops.size(), 1u);
  const double expected = 100 * 20 + 20 * 80 + (50 * 50 - 10 * 50 - 40 * 10);
  EXPECT_NEAR(filled_area(o), expected, 1e-9);
}

TEST(Region, AsDrawnStillRefusesCrossings) {
  EXPECT_THROW(region({{rect(0, 0, 100, 20), "a"}, {rect(0, 0, 20, 100), "b"}}, LoopMode::AsDrawn),
               GeometryError);
}

TEST(Region, FrameOfBarsLeavesAHole) {
  // Four bars overlapping at the corners: the union is a frame with a hole.
  const Outline o = region({{rect(0, 0, 100, 10), "s"}, {rect(90, 0, 100, 100), "e"},
                            {rect(0, 90, 100, 100), "n"}, {rect(0, 0, 10, 100), "w"}});
  ASSERT_EQ(o.parts.size(), 1u);
  ASSERT_EQ(o.loops.size(), 2u);
  EXPECT_NEAR(filled_area(o), 100 * 100 - 80 * 80, 1e-9);
}

TEST(Region, TouchingSquaresSeparate) {
  // Two squares meeting at a corner: two parts, their corners cut back by a quarter of the
  // join tolerance along each edge (so about 0.35 of it apart).
  const Tolerances tol;
  Resolution r = resolve_loops({{rect(0, 0, 10, 10), "a"}, {rect(10, 10, 20, 20), "b"}},
                               LoopMode::Region, tol);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("merged 2 loops"), std::string::npos) << r.warnings[0];
  const Outline o = build_outline(std::move(r.loops), tol);
  ASSERT_EQ(o.parts.size(), 2u);
  double gap = 1e9;
  for (Point p : o.loops[0].points)
    for (Point q : o.loops[1].points) gap = std::min(gap, distance(p, q));
  EXPECT_GT(gap, 0.3 * tol.join);
  EXPECT_LT(gap, tol.join);
  EXPECT_NEAR(filled_area(o), 200, 1e-4);
}

TEST(Region, HoleTouchingItsOuterIsUnited) {
  // DXF rule: touching loops are united, so a hole touching the plate's edge opens a notch.
  const Outline o = region({{rect(0, 0, 100, 100), "plate"}, {rect(0, 40, 20, 60), "notch"}});
  EXPECT_EQ(o.loops.size(), 1u);
  EXPECT_NEAR(filled_area(o), 100 * 100, 1e-9);
}

TEST(Region, FillRules) {
  // Two same-direction squares, one inside the other, in one filled element: nonzero fills
  // the inner one, evenodd makes it a hole.
  const std::vector<Polyline> rings{rect(0, 0, 100, 100), rect(25, 25, 75, 75)};
  std::vector<SourceLoop> nonzero, evenodd;
  for (const Polyline& r : rings) {
    nonzero.push_back({r, "path", Fill::NonZero, 0});
    evenodd.push_back({r, "path", Fill::EvenOdd, 0});
  }
  EXPECT_NEAR(filled_area(region(nonzero)), 10000, 1e-9);
  EXPECT_NEAR(filled_area(region(evenodd)), 10000 - 2500, 1e-9);
  // Reversed inner square: nonzero makes a hole too.
  nonzero[1].points = rect(25, 25, 75, 75, false);
  EXPECT_NEAR(filled_area(region(nonzero)), 7500, 1e-9);
  // Two elements: a filled disc-like square over the other's hole fills it again.
  std::vector<SourceLoop> two = evenodd;
  two.push_back({rect(40, 40, 60, 60), "patch", Fill::NonZero, 1});
  EXPECT_NEAR(filled_area(region(two)), 7500 + 400, 1e-9);
}

TEST(Region, FilledBowtieIsTwoTriangles) {
  const Outline o = region({{{{10, 10}, {110, 110}, {110, 10}, {10, 110}}, "bowtie", Fill::NonZero, 0}});
  EXPECT_EQ(o.parts.size(), 2u);
  EXPECT_NEAR(filled_area(o), 2 * 2500, 1e-4);
}

TEST(Region, SnapsOnlyTinySelfCrossings) {
  // A square whose last edge overshoots the first corner by 1 um and comes back: a tiny
  // crossing, snapped. The bowtie crosses by 50 mm: not snapped.
  const Polyline nick{{0, 0}, {100, 0}, {100, 100}, {0, 100}, {0, -0.001}, {0.001, 0.0005}};
  const Polyline fixed = snap_small_self_crossings(nick, 0.01);
  ASSERT_FALSE(fixed.empty());
  EXPECT_NEAR(std::abs(signed_area(fixed)), 10000, 0.01);
  EXPECT_TRUE(snap_small_self_crossings({{10, 10}, {110, 110}, {110, 10}, {10, 110}}, 0.01).empty());
  // In as-drawn mode the tiny crossing is still repaired, with a warning.
  Resolution r = resolve_loops({{nick, "nick"}}, LoopMode::AsDrawn, {});
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("snapped"), std::string::npos);
  EXPECT_NO_THROW(build_outline(std::move(r.loops), {}));
}
