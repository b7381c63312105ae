// One closed loop of the target as a curve parametrised by the polyline's arc length, with a
// heading that does not depend on how densely the curve was drawn. A vertex turning less
// than the corner angle is rounded by a circular fillet tangent to both edges, as wide as
// its half-edges allow while staying near enough the vertex: an arc drawn with
// 40 or 4000 chords gets the same curvature, and positions and headings agree, so a path
// through points of the curve moves along its heading. A vertex turning more stays a corner.
// Not here: anything about closure or sections.
#pragma once

#include <vector>

#include "geometry/types.hpp"

namespace kerf::planner {

class Curve {
 public:
  // `ring` closed, oriented with material on its left. A fillet passes at most
  // `into_material` (mm) from a convex vertex (it rounds the corner through the part) and at
  // most `into_waste` from a reflex one; `corner_angle` (rad) separates corners from curve.
  Curve(const geometry::Polyline& ring, double into_material, double into_waste, double corner_angle);

  double length() const { return length_; }
  geometry::Point point_at(double s) const;
  // The drawn polyline at the same arc length, without fillets: what coverage is promised on.
  geometry::Point drawn_point_at(double s) const;
  // drawn_point_at(k * step) for k = 0 .. count - 1, each the same point, walking the edges
  // once instead of searching them for every point (the coverage samples of a loop).
  std::vector<geometry::Point> drawn_points(double step, size_t count) const;
  // Heading, unwrapped: grows by +2pi per turn of a counter-clockwise loop.
  double heading_at(double s) const;
  // Mean curvature over [s - w, s + w]: the turning a blade sees between samples.
  double curvature_at(double s, double w) const;
  // Length of the drawn edge under s.
  double edge_length_at(double s) const;
  // Direction of the chord from point_at(a) to point_at(b) (a < b), unwrapped next to the
  // heading at their middle: on a circle, the heading there.
  double chord_heading(double a, double b) const;
  // Arc-length positions of the corners.
  const std::vector<double>& corner_positions() const { return corner_s_; }
  // Wraps s into [0, length).
  double wrap(double s) const;

 private:
  size_t edge_at(double s) const;  // s in [0, length)
  geometry::Point on_edge(size_t i, double s) const;  // the drawn edge i at s (start_[i] <= s)
  double turn_at(size_t vertex) const;  // turning angle at a vertex, + = left
  double theta_unwrapped(double s) const;  // s in [0, length)

  geometry::Polyline ring_;
  std::vector<double> start_, len_;  // per edge: start arc length, length
  std::vector<double> phi_;          // per edge: unwrapped direction
  std::vector<double> spread_;       // per vertex: fillet half-width along each edge (mm)
  std::vector<bool> corner_;         // per vertex
  std::vector<double> corner_s_;
  double length_ = 0.0;
  double total_turn_ = 0.0;
};

}  // namespace kerf::planner
