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
struct LineE { Point a, b; };
struct ArcE { Point c; double r, a0, a1; bool circle; Ext ext; };
struct EllipseE { Point c, major; double ratio, t0, t1; Ext ext; };
struct Vtx { Point p; double bulge; };
struct PolyE { int flags; Ext ext; std::vector<Vtx> v; };
struct VertexE { Vtx v; };
struct SplineE {
  int degree, flags;
  Point t0, t1;
  std::vector<Point> control, fit;
  std::vector<double> weights, knots;
};
struct InsertE {
  std::string name;
  Point at;
  double sx, sy, angle;
  int cols, rows;
  double col_sp, row_sp;
  Ext ext;
};
struct BlockE { Point base; int flags; };
using Data = std::variant<std::monostate, LineE, ArcE, EllipseE, PolyE, VertexE, SplineE, InsertE,
                          BlockE>;

}  // namespace kerf::formats::dxf
