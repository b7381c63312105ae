// merge_overlaps (overlaps.hpp) on hand-made edges, and winding_boundary through it on rings
// that overlap along many lines: rectangles on a unit grid, some clockwise, some repeated, and
// the same sheared so that the shared lines are diagonal. The region's area must be the count of
// grid cells the rule keeps: a piece with a wrong delta or a lost piece changes a face's winding.
#include "geometry/cgal/overlaps.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "geometry/cgal/winding.hpp"

using kerf::geometry::Point;
using kerf::geometry::Polyline;
using namespace kerf::geometry::cgal;

namespace {

bool same(const LineEdge& e, Point a, Point b, int delta, int ring) {
  return e.a == a && e.b == b && e.delta == delta && e.ring == ring;
}

// The rules as winding.hpp states them, written out here rather than taken from winding.cpp.
bool keeps(WindingRule rule, int w) {
  if (rule == WindingRule::Positive) return w >= 1;
  if (rule == WindingRule::NonZero) return w != 0;
  return w % 2 != 0;
}

double signed_area(const std::vector<Point>& ring) {
  double twice = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Point p = ring[i], q = ring[(i + 1) % ring.size()];
    twice += p.x * q.y - q.x * p.y;
  }
  return twice / 2;
}

}  // namespace

TEST(MergeOverlaps, PiecesCarryTheSummedDeltasAndTheirRing) {
  const std::vector<LineEdge> in = {
      {{0, 0}, {10, 0}, +1, 0},  // overlaps the next over 5..10
      {{5, 0}, {15, 0}, -1, 1},
      {{20, 0}, {30, 0}, +1, 0},  // on the same line, apart
      {{0, 0}, {0, 5}, +1, 0},    // meets the first at a point only
  };
  const std::vector<LineEdge> out = merge_overlaps(in);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_TRUE(same(out[0], {0, 0}, {5, 0}, +1, 0));
  EXPECT_TRUE(same(out[1], {5, 0}, {10, 0}, 0, -2));  // they cancel, as CGAL's merge keeps them
  EXPECT_TRUE(same(out[2], {10, 0}, {15, 0}, -1, 1));
  EXPECT_TRUE(same(out[3], in[2].a, in[2].b, +1, 0));
  EXPECT_TRUE(same(out[4], in[3].a, in[3].b, +1, 0));
}

TEST(MergeOverlaps, EdgesThatOnlyTouchOrCrossAreKeptAsTheyAre) {
  const std::vector<LineEdge> in = {
      {{0, 0}, {1, 0}, +1, 0}, {{1, 0}, {2, 0}, +1, 0},     // end to end on one line
      {{0, -1}, {2, 1}, -1, 1}, {{0, 1}, {2, -1}, +1, 1},   // crossing
      {{3, 0}, {3, 4}, +1, 2}, {{3, 4}, {3, 6}, -1, 2},     // vertical, end to end
  };
  const std::vector<LineEdge> out = merge_overlaps(in);
  ASSERT_EQ(out.size(), in.size());
  for (size_t i = 0; i < in.size(); ++i) EXPECT_TRUE(same(out[i], in[i].a, in[i].b, in[i].delta, in[i].ring)) << i;
}

TEST(MergeOverlaps, ASetJoinsThroughAnEdgeThatOverlapsTwoOthers) {
  const std::vector<LineEdge> in = {
      {{0, 0}, {4, 4}, +1, 0}, {{7, 7}, {9, 9}, +1, 0}, {{3, 3}, {8, 8}, +1, 0}};  // the first two meet only through the third
  const std::vector<LineEdge> out = merge_overlaps(in);
  ASSERT_EQ(out.size(), 5u);
  const int deltas[] = {1, 2, 1, 2, 1};
  const double ends[] = {0, 3, 4, 7, 8, 9};
  for (size_t i = 0; i < out.size(); ++i) EXPECT_TRUE(same(out[i], {ends[i], ends[i]}, {ends[i + 1], ends[i + 1]}, deltas[i], 0)) << i;
}

TEST(WindingBoundary, OverlappingRectanglesGiveTheAreaOfTheCellsTheRuleKeeps) {
  std::mt19937 rng(20261224);
  std::uniform_int_distribution<int> coord(0, 6), count(2, 9), coin(0, 3), shear(0, 2);
  constexpr int kGrid = 6;
  for (int trial = 0; trial < 600; ++trial) {
    std::vector<Polyline> rings;
    std::vector<std::vector<int>> winding(kGrid, std::vector<int>(kGrid, 0));
    const int n = count(rng);
    const int s = shear(rng);  // (x, y) -> (x + s y, y): area and collinearity kept, exactly
    for (int k = 0; k < n; ++k) {
      int x0 = coord(rng), x1 = coord(rng), y0 = coord(rng), y1 = coord(rng);
      if (x0 == x1 || y0 == y1) continue;
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      const bool clockwise = coin(rng) == 0;
      const int copies = coin(rng) == 1 ? 3 : 1;
      auto p = [s](double x, double y) { return Point{x + s * y, y}; };
      // Extra points on the edges at every unit, so that edges of other rings overlap in part.
      Polyline r;
      for (int x = x0; x < x1; ++x) r.push_back(p(x, y0));
      for (int y = y0; y < y1; ++y) r.push_back(p(x1, y));
      for (int x = x1; x > x0; --x) r.push_back(p(x, y1));
      for (int y = y1; y > y0; --y) r.push_back(p(x0, y));
      if (clockwise) std::reverse(r.begin(), r.end());
      for (int c = 0; c < copies; ++c) rings.push_back(r);
      for (int x = x0; x < x1; ++x)
        for (int y = y0; y < y1; ++y) winding[x][y] += (clockwise ? -1 : 1) * copies;
    }
    if (rings.empty()) continue;
    for (WindingRule rule : {WindingRule::Positive, WindingRule::NonZero, WindingRule::EvenOdd}) {
      double expected = 0;
      for (const auto& column : winding)
        for (int w : column) expected += keeps(rule, w) ? 1.0 : 0.0;
      double area = 0;
      for (const WindingLoop& loop : winding_boundary(rings, rule)) area += signed_area(loop.points);
      ASSERT_DOUBLE_EQ(area, expected) << "trial " << trial << " rule " << static_cast<int>(rule);
    }
  }
}
