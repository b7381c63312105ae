// Fit-point splines as CAD programs draw them: the cubic B-spline through the fit points by
// global interpolation with end derivatives (Piegl & Tiller, The NURBS Book, 9.2.2), the same
// construction as ezdxf's fit_points_to_cad_cv, which is written to match BricsCAD:
//  - parameters by chord length, normalised to [0, 1];
//  - "natural" knots: 0 0 0 0, the interior parameters t1 .. t(n-2), 1 1 1 1;
//  - end derivatives: the given start and end tangents, or else the 5-point estimates
//    (Akima's weights, P&T 9.3.4) at the two ends, each scaled to the total chord length.
// The degree stored in a file is ignored: such splines are always cubic.
// Not here: flattening (flatten_nurbs does that) or the DXF closed flag (the reader's rule).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "geometry/types.hpp"

namespace kerf::geometry {

struct CubicBSpline {
  std::vector<double> knots;  // control.size() + 4 values
  Polyline control;
};

// At least two distinct consecutive fit points (repeats are dropped first); two points without
// tangents give the straight segment (the chord is their tangent). Tangents are directions (any length > 0); a zero or
// non-finite one counts as not given. Throws std::invalid_argument for fewer than two points.
CubicBSpline cad_fit_spline(std::span<const Point> fit, std::optional<Point> start_tangent,
                            std::optional<Point> end_tangent);

}  // namespace kerf::geometry
