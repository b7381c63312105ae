// Random star-shaped rings for the region tests: points at sorted random angles round a
// centre, at random radii, rounded to a half-unit grid so that vertices share columns and
// rows, edges are vertical and points are collinear. Simple unless rounding folds an edge.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/types.hpp"

namespace kerf::test {

// A ring of min_points..max_points points round (cx, cy) with radii in [r0, r1], without
// repeated consecutive points or a closing point equal to the first.
inline geometry::Polyline random_star(std::mt19937& rng, double cx, double cy, double r0, double r1,
                                      int min_points, int max_points) {
  std::uniform_real_distribution<double> radius(r0, r1), turn(0.0, 2.0 * std::numbers::pi);
  std::uniform_int_distribution<int> count(min_points, max_points);
  std::vector<double> angles(static_cast<size_t>(count(rng)));
  for (double& a : angles) a = turn(rng);
  std::sort(angles.begin(), angles.end());
  geometry::Polyline ring;
  for (double a : angles) {
    const double r = radius(rng);
    const geometry::Point p{std::round(2.0 * (cx + r * std::cos(a))) / 2.0,
                            std::round(2.0 * (cy + r * std::sin(a))) / 2.0};
    if (ring.empty() || p != ring.back()) ring.push_back(p);
  }
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

}  // namespace kerf::test
