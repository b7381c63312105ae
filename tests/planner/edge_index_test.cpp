// EdgeIndex against geometry::cgal::SegmentTree, the CGAL AABB tree it replaces in the
// WasteMap: the same nearest points and distances (as doubles) and the same crossing sets.
#include "planner/edge_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "geometry/cgal/segment_tree.hpp"
#include "tests/geometry/random_star.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;
using geometry::cgal::Segment;

// Rings of a few stars (vertices on a half-unit grid: shared rows and columns, vertical
// edges, collinear runs) and a sheet of axis-aligned rectangles cut into short edges.
std::vector<Segment> test_segments(std::mt19937& rng) {
  std::vector<Segment> segs;
  for (int k = 0; k < 6; ++k) {
    const geometry::Polyline ring = test::random_star(rng, 60.0 * k, 25.0 * (k % 2), 5.0, 40.0, 3, 60);
    for (size_t i = 0; i < ring.size(); ++i) segs.push_back({ring[i], ring[(i + 1) % ring.size()]});
  }
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 5; ++c) {
      const Point o{400.0 + 90.0 * c, 60.0 * r};
      const Point corners[] = {o, o + Point{80, 0}, o + Point{80, 50}, o + Point{0, 50}};
      for (int e = 0; e < 4; ++e)
        for (int j = 0; j < 7; ++j) {
          const Point p = corners[e], q = corners[(e + 1) % 4];
          segs.push_back({p + (j / 7.0) * (q - p), p + ((j + 1) / 7.0) * (q - p)});
        }
    }
  return segs;
}

TEST(EdgeIndex, AnswersAsTheSegmentTree) {
  std::mt19937 rng(7);
  const std::vector<Segment> segs = test_segments(rng);
  const geometry::cgal::SegmentTree tree(segs);
  const EdgeIndex index(segs);
  ASSERT_FALSE(index.empty());
  std::uniform_real_distribution<double> x(-60.0, 900.0), y(-60.0, 260.0), step(-80.0, 80.0);
  int same_segment = 0, crossing = 0;
  std::vector<size_t> buffer{7, 7, 7};  // not empty: intersected(a, b, out) clears it
  for (int k = 0; k < 20000; ++k) {
    // Grid points too: on vertices, edges and the lines through them, where ties and
    // touching contacts are.
    const bool on_grid = k % 4 == 0;
    const Point q = on_grid ? Point{std::round(2 * x(rng)) / 2, std::round(2 * y(rng)) / 2} : Point{x(rng), y(rng)};
    const auto a = tree.nearest(q), b = index.nearest(q);
    ASSERT_EQ(a.distance, b.distance) << q.x << ", " << q.y;
    if (a.index == b.index) {
      ++same_segment;
      EXPECT_EQ(a.point, b.point);
    }
    const Point r = on_grid ? Point{std::round(2 * (q.x + step(rng))) / 2, q.y} : q + Point{step(rng), step(rng)};
    std::vector<size_t> want = tree.intersected(q, r), got = index.intersected(q, r);
    // Into a buffer kept from the last query (the waste map's chords): the same list.
    index.intersected(q, r, buffer);
    ASSERT_EQ(buffer, got);
    std::sort(want.begin(), want.end());
    std::sort(got.begin(), got.end());
    ASSERT_EQ(want, got) << q.x << ", " << q.y << " to " << r.x << ", " << r.y;
    if (!want.empty()) ++crossing;
  }
  // Ties (a vertex shared by two edges) may name either edge; most queries have none.
  EXPECT_GT(same_segment, 15000);
  EXPECT_GT(crossing, 2000);
  // A degenerate query meets what a hair-long segment there meets.
  const Point v = segs.front().a;
  std::vector<size_t> want = tree.intersected(v, v), got = index.intersected(v, v);
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_FALSE(got.empty());
  EXPECT_EQ(want, got);
}

// Boxes are kept in floats rounded outwards: coordinates beyond float's range still bound.
TEST(EdgeIndex, CoordinatesBeyondFloatsAnswerAsTheSegmentTree) {
  std::vector<Segment> segs;
  for (int k = 0; k < 40; ++k) {
    const double x = 1e39 * (k % 2 ? 1 : -1) + 1e37 * k, y = 3e38 * (k % 3);
    segs.push_back({{x, y}, {x + 2e37, y - 1e37}});
    segs.push_back({{0.5 * k, 0.25 * k}, {0.5 * k + 1, 0.25 * k - 3}});
  }
  const geometry::cgal::SegmentTree tree(segs);
  const EdgeIndex index(segs);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> near(-5.0, 25.0), far(-2e39, 2e39);
  for (int k = 0; k < 2000; ++k) {
    const Point q = k % 2 ? Point{near(rng), near(rng)} : Point{far(rng), far(rng)};
    ASSERT_EQ(tree.nearest(q).distance, index.nearest(q).distance) << q.x << ", " << q.y;
    const Point r = k % 2 ? Point{near(rng), near(rng)} : Point{far(rng), far(rng)};
    std::vector<size_t> want = tree.intersected(q, r), got = index.intersected(q, r);
    std::sort(want.begin(), want.end());
    std::sort(got.begin(), got.end());
    ASSERT_EQ(want, got);
  }
}

TEST(EdgeIndex, EmptyMeetsNothing) {
  const EdgeIndex index({});
  EXPECT_TRUE(index.empty());
  EXPECT_TRUE(index.intersected({0, 0}, {1, 1}).empty());
}

}  // namespace
}  // namespace kerf::planner
