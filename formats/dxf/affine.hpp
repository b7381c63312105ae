// Plane affine maps for the DXF reader: entity coordinates through OCS, INSERT placements and
// units to mm. Plain values; no flattening. Private to the DXF reader.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "formats/dxf/entities.hpp"

namespace kerf::formats::dxf {

// p -> (a x + b y + tx, c x + d y + ty)
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, tx = 0, ty = 0;

  Point apply(Point p) const { return {a * p.x + b * p.y + tx, c * p.x + d * p.y + ty}; }
  // this after o
  Affine after(const Affine& o) const {
    return {a * o.a + b * o.c, a * o.b + b * o.d, c * o.a + d * o.c, c * o.b + d * o.d,
            a * o.tx + b * o.ty + tx, c * o.tx + d * o.ty + ty};
  }
  // Largest singular value: how much a local distance can grow.
  double stretch() const {
    const double s = 0.5 * (a * a + b * b + c * c + d * d);
    const double det = a * d - b * c;
    return std::sqrt(s + std::sqrt(std::max(0.0, s * s - det * det)));
  }
  static Affine translate(Point t) { return {1, 0, 0, 1, t.x, t.y}; }
  static Affine scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
  static Affine rotate(double rad) {
    const double cs = std::cos(rad), sn = std::sin(rad);
    return {cs, -sn, sn, cs, 0, 0};
  }
};

// Object coordinate systems parallel to the XY plane: +Z is the identity, -Z mirrors
// x (the arbitrary axis algorithm gives Ax = (-1, 0, 0), Ay = (0, 1, 0)). nullopt for an
// extrusion off the Z axis: kerf does not read tilted entities.
inline std::optional<Affine> ocs(const Ext& e) {
  const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  if (!(n > 0)) return Affine{};
  if (std::hypot(e[0], e[1]) > 1e-9 * n) return std::nullopt;
  return e[2] > 0 ? Affine{} : Affine::scale(-1, 1);
}

}  // namespace kerf::formats::dxf
