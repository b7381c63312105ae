// find_contacts' first pass (any_contact, runs of edges boxed together) against every pair of
// edges tested exactly: the same answer for every run length, on rings that cross, touch,
// overlap, fold back or keep apart. Rings on a half-unit grid, so that contacts at vertices,
// collinear overlaps and shared columns are common.
#include "geometry/cgal/contacts.hpp"

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tests/geometry/random_star.hpp"

using kerf::geometry::Point;
using kerf::geometry::Polyline;
using namespace kerf::geometry::cgal;

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_2 at(const Polyline& r, size_t i) {
  const Point p = r[i % r.size()];
  return {p.x, p.y};
}

// Every two edges that are not consecutive in one ring, and every fold-back of two
// consecutive ones (rings of more than three points), by CGAL's exact tests.
bool brute_force_contact(const std::vector<Polyline>& rings) {
  for (size_t r = 0; r < rings.size(); ++r) {
    const size_t n = rings[r].size();
    for (size_t i = 0; n > 3 && i < n; ++i) {
      const auto a = at(rings[r], i), v = at(rings[r], i + 1), b = at(rings[r], i + 2);
      if (CGAL::collinear(a, v, b) && !CGAL::collinear_are_ordered_along_line(a, v, b)) return true;
    }
  }
  for (size_t r = 0; r < rings.size(); ++r)
    for (size_t s = r; s < rings.size(); ++s)
      for (size_t i = 0; i < rings[r].size(); ++i)
        for (size_t j = 0; j < rings[s].size(); ++j) {
          const size_t n = rings[r].size();
          if (r == s && (j <= i || (i + 1) % n == j || (j + 1) % n == i)) continue;
          const Kernel::Segment_2 e(at(rings[r], i), at(rings[r], i + 1)), f(at(rings[s], j), at(rings[s], j + 1));
          if (CGAL::do_intersect(e, f)) return true;
        }
  return false;
}

// A star-shaped ring of 3 to 40 points round (cx, cy); now and then a spike (a point on the
// way back along the previous edge).
Polyline ring(std::mt19937& rng, double cx, double cy) {
  std::uniform_int_distribution<int> coin(0, 9);
  Polyline r = kerf::test::random_star(rng, cx, cy, 2.0, 9.0, 3, 40);
  if (r.size() >= 3 && coin(rng) == 0) r.insert(r.begin() + 2, 0.5 * (r[0] + r[1]));  // r0 r1 mid: folds back
  return r;
}

}  // namespace

TEST(Contacts, FirstPassAgreesWithEveryPairForEveryRunLength) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> rings_in(1, 4);
  std::uniform_real_distribution<double> place(0.0, 24.0);
  int met = 0, apart = 0;
  for (int k = 0; k < 1500; ++k) {
    std::vector<Polyline> rings;
    for (int g = rings_in(rng); g > 0; --g) rings.push_back(ring(rng, place(rng), place(rng)));
    if (std::any_of(rings.begin(), rings.end(), [](const Polyline& r) { return r.size() < 3; })) continue;
    SCOPED_TRACE(k);
    const bool expected = brute_force_contact(rings);
    for (size_t run : {1, 2, 3, 5, 8, 64}) EXPECT_EQ(any_contact(rings, run), expected) << "run " << run;
    const Contacts c = find_contacts(rings);
    const bool found = !c.pairs.empty() || std::find(c.self.begin(), c.self.end(), true) != c.self.end();
    EXPECT_EQ(found, expected);
    (expected ? met : apart)++;
  }
  EXPECT_GT(met, 300);  // both kinds of case are common
  EXPECT_GT(apart, 300);
}
