// Test helper: how near a plan's path comes to a point (mm), over every straight piece of it.
#pragma once

#include <algorithm>
#include <cmath>

#include "planner/plan.hpp"

namespace kerf::test {

inline double distance_to_path(const planner::Plan& plan, geometry::Point q) {
  double nearest = INFINITY;
  for (const auto& run : plan.path)
    for (size_t i = 1; i < run.points.size(); ++i) {
      const geometry::Point a = run.points[i - 1].pose.p, b = run.points[i].pose.p, ab = b - a;
      const double len2 = geometry::dot(ab, ab);
      const double u = len2 > 0 ? std::clamp(geometry::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
      nearest = std::min(nearest, geometry::distance(q, a + u * ab));
    }
  return nearest;
}

}  // namespace kerf::test
