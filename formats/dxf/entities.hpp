// The entity data dxflib reads (pass 2, collector.hpp), one Data per record of the structure
// check, in the entity's own coordinates and drawing units. Plain values: nothing here
// flattens or transforms them (builder.hpp does). Private to the DXF reader.
#pragma once

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "geometry/types.hpp"

namespace kerf::formats::dxf {

using geometry::Point;

using Ext = std::array<double, 3>;  // extrusion direction (group 210/220/230)
// Each compares exactly (==), for fuzz_dxf, which reads the same bytes on one thread and on two.
struct LineE {
  Point a, b;
  bool operator==(const LineE&) const = default;
};
struct ArcE {
  Point c;
  double r, a0, a1;
  bool circle;
  Ext ext;
  bool operator==(const ArcE&) const = default;
};
struct EllipseE {
  Point c, major;
  double ratio, t0, t1;
  Ext ext;
  bool operator==(const EllipseE&) const = default;
};
struct Vtx {
  Point p;
  double bulge;
  bool operator==(const Vtx&) const = default;
};
struct PolyE {
  int flags;
  Ext ext;
  std::vector<Vtx> v;
  bool operator==(const PolyE&) const = default;
};
struct VertexE {
  Vtx v;
  bool operator==(const VertexE&) const = default;
};
struct SplineE {
  int degree, flags;
  Point t0, t1;
  std::vector<Point> control, fit;
  std::vector<double> weights, knots;
  bool operator==(const SplineE&) const = default;
};
struct InsertE {
  std::string name;
  Point at;
  double sx, sy, angle;
  int cols, rows;
  double col_sp, row_sp;
  Ext ext;
  bool operator==(const InsertE&) const = default;
};
struct BlockE {
  Point base;
  int flags;
  bool operator==(const BlockE&) const = default;
};
using Data = std::variant<std::monostate, LineE, ArcE, EllipseE, PolyE, VertexE, SplineE, InsertE,
                          BlockE>;

}  // namespace kerf::formats::dxf
