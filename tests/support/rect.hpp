// The axis-aligned rectangle as a closed ring, for geometry tests.
#pragma once

#include <algorithm>

#include "geometry/types.hpp"

namespace kerf::test {

inline geometry::Polyline rect(double x0, double y0, double x1, double y1, bool ccw = true) {
  geometry::Polyline r{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (!ccw) std::reverse(r.begin(), r.end());
  return r;
}

}  // namespace kerf::test
