// Least-squares circle through points (Kasa's algebraic fit), and the test `kerf diff` uses to
// decide that a plan is one circle, so that it can report radial error as the paper does.
// It does not fit arcs or ellipses, and it does not reject outliers.
#pragma once

#include <optional>
#include <vector>

namespace kerf::diff {

struct Circle {
  double cx = 0.0, cy = 0.0;  // mm
  double radius = 0.0;        // mm
};

struct XY {
  double x = 0.0, y = 0.0;
};

// Kasa fit: minimises the sum of (|p - c|^2 - r^2)^2, a linear problem (Eigen). Exact for
// points on a circle; nullopt for fewer than 3 points or points on a line.
std::optional<Circle> fit_circle(const std::vector<XY>& points);

// The circle, when every point lies within `tolerance_mm` of the fitted circle and the points
// go (nearly) all the way round it; otherwise nullopt.
std::optional<Circle> as_one_circle(const std::vector<XY>& points, double tolerance_mm);

}  // namespace kerf::diff
