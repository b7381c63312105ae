// Affine transforms, [a b c d e f] as SVG writes them: x' = a x + c y + e, y' = b x + d y + f.
// Plain values for the SVG reader (element user space to root user space, and on to mm).
// Private to the SVG reader.
#pragma once

#include <algorithm>
#include <cmath>

#include "geometry/types.hpp"

namespace kerf::formats::svg {

struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  Affine operator*(const Affine& m) const {
    return {a * m.a + c * m.b, b * m.a + d * m.b, a * m.c + c * m.d,
            b * m.c + d * m.d, a * m.e + c * m.f + e, b * m.e + d * m.f + f};
  }
  geometry::Point apply(geometry::Point p) const {
    return {a * p.x + c * p.y + e, b * p.x + d * p.y + f};
  }
  // Largest singular value of the linear part: the most any length is stretched.
  double stretch() const {
    const double s = a * a + b * b + c * c + d * d;
    const double det = a * d - b * c;
    return std::sqrt(0.5 * (s + std::sqrt(std::max(0.0, s * s - 4 * det * det))));
  }
  double det() const { return a * d - b * c; }
  bool finite() const {
    return std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d) &&
           std::isfinite(e) && std::isfinite(f);
  }
};

}  // namespace kerf::formats::svg
