// Curves flattened into polylines whose chords stay within a tolerance of the curve.
// Each function returns the points from the curve's start to its end, both included, and counts
// them against a PointBudget (point_budget.hpp) before storing any: past the budget it throws
// PointLimitError. Without a budget argument a call has one of its own (kMaxDrawingPoints).
// Not here: parsing any file format, or deciding where a curve belongs.
#pragma once

#include <span>

#include "geometry/point_budget.hpp"
#include "geometry/types.hpp"

namespace kerf::geometry {

// Circular arc about `centre`, from angle `start` sweeping `sweep` radians (positive = CCW).
Polyline flatten_arc(Point centre, double radius, double start, double sweep, double chord_tol,
                     PointBudget& budget);

// Elliptical arc: centre, semi-axis vector `major` (its length is the major radius),
// minor radius = ratio * |major|, parameters t0..t1 (radians, t1 > t0 goes CCW).
Polyline flatten_ellipse(Point centre, Point major, double ratio, double t0, double t1,
                         double chord_tol, PointBudget& budget);

Polyline flatten_quadratic(Point p0, Point p1, Point p2, double chord_tol, PointBudget& budget);
Polyline flatten_cubic(Point p0, Point p1, Point p2, Point p3, double chord_tol, PointBudget& budget);

// Non-uniform rational B-spline. `weights` may be empty (all 1). `knots` has
// control.size() + degree + 1 entries. Throws std::invalid_argument on inconsistent data.
Polyline flatten_nurbs(int degree, std::span<const double> knots, std::span<const Point> control,
                       std::span<const double> weights, double chord_tol, PointBudget& budget);

// The same, each call with a budget of its own.
Polyline flatten_arc(Point centre, double radius, double start, double sweep, double chord_tol);
Polyline flatten_ellipse(Point centre, Point major, double ratio, double t0, double t1,
                         double chord_tol);
Polyline flatten_quadratic(Point p0, Point p1, Point p2, double chord_tol);
Polyline flatten_cubic(Point p0, Point p1, Point p2, Point p3, double chord_tol);
Polyline flatten_nurbs(int degree, std::span<const double> knots, std::span<const Point> control,
                       std::span<const double> weights, double chord_tol);

// Angle step that keeps the sagitta of a chord on a circle of `radius` within `chord_tol`.
double arc_step(double radius, double chord_tol);

}  // namespace kerf::geometry
