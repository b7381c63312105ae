// winding_boundary's path for rings that do not meet (RingContacts::None: nesting and
// orientation alone, no arrangement) against the exact arrangement: the same loops, in the
// same order, from the same first vertex. Rings on a half-unit grid, so that vertices share x
// or y, edges are vertical and points are collinear; groups side by side share columns and
// rows, so the nesting sweep meets many edges at once.
#include "geometry/cgal/winding.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/cgal/contacts.hpp"
#include "tests/geometry/random_star.hpp"

using kerf::geometry::Point;
using kerf::geometry::Polyline;
using namespace kerf::geometry::cgal;

namespace {

// A star-shaped ring of 3 to 12 points round (cx, cy) with radii in [r0, r1].
Polyline star(std::mt19937& rng, double cx, double cy, double r0, double r1) {
  return kerf::test::random_star(rng, cx, cy, r0, r1, 3, 12);
}

// A rectangle round (cx, cy), 10 by 20, with extra collinear points, from a random corner.
Polyline box(std::mt19937& rng, double cx, double cy) {
  std::uniform_int_distribution<int> coin(0, 1), shift(0, 7);
  Polyline r{{cx - 5, cy - 10}, {cx, cy - 10}, {cx + 5, cy - 10}, {cx + 5, cy}, {cx + 5, cy + 10}, {cx - 5, cy + 10}, {cx - 5, cy}};
  if (coin(rng)) r.erase(r.begin() + 1);
  if (coin(rng)) std::reverse(r.begin(), r.end());
  std::rotate(r.begin(), r.begin() + shift(rng) % static_cast<long>(r.size()), r.end());
  return r;
}

// Groups of nested stars (each ring well inside the next), reversed or rotated at random.
// An outer star of few points often cuts through the inner ones (long chords): such cases
// break the promise and are left out.
std::vector<Polyline> nested_stars(std::mt19937& rng) {
  std::uniform_int_distribution<int> groups(1, 3), depth(1, 3), cell(0, 3), coin(0, 1), shift(0, 11);
  std::vector<Polyline> rings;
  for (int g = groups(rng); g > 0; --g) {
    const double cx = 100.0 * g, cy = 100.0 * cell(rng);  // groups apart, rows often shared
    if (coin(rng)) rings.push_back(box(rng, cx + 50.0, cy));  // a neighbour in the same column
    for (int d = depth(rng); d > 0; --d) {
      Polyline r = star(rng, cx, cy, 14.0 * d - 6.0, 14.0 * d);
      if (coin(rng)) std::reverse(r.begin(), r.end());
      std::rotate(r.begin(), r.begin() + shift(rng) % static_cast<long>(r.size()), r.end());
      rings.push_back(std::move(r));
    }
  }
  return rings;
}

}  // namespace

TEST(WindingBoundary, NestingForRingsThatDoNotMeetGivesTheArrangementsLoops) {
  std::mt19937 rng(7);
  int checked = 0;
  for (int k = 0; k < 3000; ++k) {
    const std::vector<Polyline> rings = nested_stars(rng);
    if (std::any_of(rings.begin(), rings.end(), [](const Polyline& r) { return r.size() < 3; })) continue;
    if (!find_contacts(rings).none()) continue;  // the promise must hold
    for (WindingRule rule : {WindingRule::Positive, WindingRule::NonZero, WindingRule::EvenOdd}) {
      SCOPED_TRACE(k);
      const auto exact = winding_boundary(rings, rule, RingContacts::Unknown);
      const auto fast = winding_boundary(rings, rule, RingContacts::None);
      ASSERT_EQ(fast.size(), exact.size());
      for (size_t i = 0; i < exact.size(); ++i) {
        EXPECT_EQ(fast[i].source, exact[i].source);
        EXPECT_EQ(fast[i].points, exact[i].points);
      }
      // The boundary is its own union (region.cpp takes one element's loops as they are): the
      // arrangement of those loops under Positive gives them back, in order, from the same start.
      std::vector<Polyline> loops;
      for (const auto& w : fast) loops.push_back(w.points);
      const auto again = winding_boundary(loops, WindingRule::Positive, RingContacts::Unknown);
      ASSERT_EQ(again.size(), loops.size());
      for (size_t i = 0; i < loops.size(); ++i) {
        EXPECT_EQ(again[i].source, static_cast<int>(i));
        EXPECT_EQ(again[i].points, loops[i]);
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 800);  // enough cases keep their promise
}

TEST(WindingBoundary, ContactsKnowFlatTriangles) {
  EXPECT_FALSE(find_contacts({{{0, 0}, {1, 0}, {2, 0}}}).none());
  EXPECT_TRUE(find_contacts({{{0, 0}, {1, 0}, {1, 1}}}).none());
  EXPECT_FALSE(find_contacts({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{4, 0}, {8, 0}, {8, 4}}}).none());
}
