// find_crossing (broad phase, then the exact sweep on the edges that meet) against the exact
// sweep over every edge, which it replaced: the same point and the same loops, on random
// rings drawn on a coarse grid so that vertices touch, edges overlap and spikes fold back.
#include "geometry/cgal/crossings.hpp"

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_sweep_2_algorithms.h>
#include <CGAL/exceptions.h>
#include <gtest/gtest.h>

#include <list>
#include <random>

using kerf::geometry::Point;
using kerf::geometry::Polyline;
using kerf::geometry::cgal::Crossing;
using kerf::geometry::cgal::find_crossing;

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<Kernel>;

// The previous find_crossing: CGAL's sweep over every edge, owners in input order.
std::optional<Crossing> sweep_every_edge(const std::vector<const Polyline*>& loops) {
  std::vector<Traits::Curve_2> segments;
  std::vector<size_t> owner;
  for (size_t l = 0; l < loops.size(); ++l) {
    const Polyline& r = *loops[l];
    for (size_t i = 0; i < r.size(); ++i) {
      const Point a = r[i], b = r[(i + 1) % r.size()];
      if (a == b) continue;
      segments.emplace_back(Kernel::Point_2(a.x, a.y), Kernel::Point_2(b.x, b.y));
      owner.push_back(l);
    }
  }
  std::list<Kernel::Point_2> points;
  CGAL::compute_intersection_points(segments.begin(), segments.end(), std::back_inserter(points), false);
  if (points.empty()) return std::nullopt;
  const Kernel::Point_2& p = points.front();
  Crossing c;
  c.at = {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
  bool first = false;
  for (size_t s = 0; s < segments.size(); ++s) {
    if (!Kernel::Segment_2(segments[s].source(), segments[s].target()).has_on(p)) continue;
    if (!first) {
      c.loop_a = c.loop_b = owner[s];
      first = true;
    } else if (owner[s] != c.loop_a) {
      c.loop_b = owner[s];
      break;
    }
  }
  return c;
}

// Returns false when CGAL's sweep refuses the rings by one of its own preconditions. Those are
// checked only in Debug builds (without NDEBUG): there, a few of the random grid cases (many
// crossings and overlapping edges among three rings; 1 to 3 of 3000, and which ones varies
// from run to run) fail one inside the sweep's status structure (Multiset.h), in the old
// sweep over every edge or in find_crossing's sweep over fewer edges. Release builds compare
// every case.
bool expect_same(const std::vector<Polyline>& rings) {
  std::vector<const Polyline*> ptrs;
  for (const Polyline& r : rings) ptrs.push_back(&r);
  std::optional<Crossing> want, got;
  try {
    want = sweep_every_edge(ptrs);
    got = find_crossing(ptrs);
  } catch (const CGAL::Precondition_exception&) {
    return false;
  }
  EXPECT_EQ(got.has_value(), want.has_value());
  if (!want || !got) return true;
  EXPECT_EQ(got->at, want->at);
  EXPECT_EQ(got->loop_a, want->loop_a);
  EXPECT_EQ(got->loop_b, want->loop_b);
  return true;
}

}  // namespace

TEST(FindCrossing, AgreesWithTheFullSweepOnRandomGridRings) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(0, 6), size(3, 7), count(1, 3);
  int crossings = 0, refused = 0;
  constexpr int kCases = 3000;
  for (int k = 0; k < kCases; ++k) {
    std::vector<Polyline> rings(static_cast<size_t>(count(rng)));
    for (Polyline& r : rings) {
      const int n = size(rng);
      for (int i = 0; i < n; ++i) r.push_back({0.5 * coord(rng), 0.5 * coord(rng)});
    }
    SCOPED_TRACE(k);
    if (!expect_same(rings)) {
      ++refused;
      continue;
    }
    std::vector<const Polyline*> ptrs;
    for (const Polyline& r : rings) ptrs.push_back(&r);
    crossings += find_crossing(ptrs).has_value();
  }
  // Both outcomes are exercised, not only the common one.
  EXPECT_GT(crossings, kCases / 10);
  EXPECT_LT(crossings, kCases);
  // Refusals are CGAL's Debug checks on rare degenerate cases, never in Release.
  EXPECT_LE(refused, kCases / 100);
}

TEST(FindCrossing, AgreesOnContactsAtVertices) {
  // A spike folding back to a vertex of another loop; two squares sharing a corner; a
  // figure eight through one vertex; a T junction; an overlapping edge; simple loops apart.
  EXPECT_TRUE(expect_same({{{5, 0}, {5, 5}, {9, 5}, {9, 9}}, {{0, 0}, {10, 0}, {5, 0}, {5, 3}, {0, 3}}}));
  EXPECT_TRUE(expect_same({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{1, 1}, {2, 1}, {2, 2}, {1, 2}}}));
  EXPECT_TRUE(expect_same({{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}}));
  EXPECT_TRUE(expect_same({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{2, 0}, {3, -2}, {1, -2}}}));
  EXPECT_TRUE(expect_same({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{1, 0}, {3, 0}, {2, -2}}}));
  EXPECT_TRUE(expect_same({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{5, 0}, {9, 0}, {9, 4}}}));
  const Polyline square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_FALSE(find_crossing({&square}).has_value());
}
