// SPLINE: NURBS from control points, or, without them, the cubic CAD programs draw through the
// fit points (geometry/fit_spline.hpp: ezdxf's fit_points_to_cad_cv): chord-length knots, end
// tangents from groups 12/13 when given, else estimated. With the closed flag the first fit
// point is appended when the last does not repeat it, so the curve closes.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formats/dxf/builder.hpp"
#include "formats/dxf/values.hpp"
#include "geometry/fit_spline.hpp"
#include "geometry/flatten.hpp"

namespace kerf::formats::dxf {
namespace {

// Degrees past this are bad data: CAD programs write 2 to 5, and flatten_nurbs's cost grows with
// the square of the degree (tests/formats/dxf_reader_test.cpp, DxfBadInput.GeneratedFiles).
constexpr int kMaxSplineDegree = 25;

// Points flatten_nurbs gives, for refusing before it runs (its evaluations cost up to the square
// of the degree a point). Heuristic bound: the curve is no longer and turns no more than its
// control polygon.
double point_estimate(const std::vector<Point>& control, double tol) {
  double polygon = 0;
  for (size_t i = 1; i < control.size(); ++i) polygon += g::distance(control[i - 1], control[i]);
  const double n = static_cast<double>(control.size());
  return n + std::sqrt(polygon * kPi * n / tol);
}

}  // namespace

void Builder::spline(size_t id, const std::string& layer, const Context& ctx, const SplineE& s) {
  const Affine& m = ctx.m;
  const double tol = local_tol(m);
  for (Point p : s.control) check_size(id, layer, ctx, m, g::norm(p), "control point distance");
  for (Point p : s.fit) check_size(id, layer, ctx, m, g::norm(p), "fit point distance");
  Polyline pts;
  if (!s.control.empty()) {
    if (s.degree < 1 || s.degree > kMaxSplineDegree)
      fail(id, layer, ctx, "bad spline data: degree " + std::to_string(s.degree));
    if (!points_.fits(point_estimate(s.control, tol))) throw g::PointLimitError(points_.limit());
    std::vector<double> w = s.weights;
    if (std::all_of(w.begin(), w.end(), [](double x) { return x == 1.0; })) w.clear();
    try {
      pts = g::flatten_nurbs(s.degree, s.knots, s.control, w, tol, points_);
    } catch (const std::invalid_argument& e) {
      fail(id, layer, ctx, std::string("bad spline data: ") + e.what());
    }
  } else {
    pts = fit_spline(id, layer, ctx, s, tol);
  }
  emit(id, layer, ctx, m, std::move(pts), false);
}

Polyline Builder::fit_spline(size_t id, const std::string& layer, const Context& ctx,
                             const SplineE& s, double tol) {
  std::vector<Point> fit = s.fit;
  const bool closed = (s.flags & 1) != 0;
  if (closed && fit.size() > 2 && !(fit.front() == fit.back())) fit.push_back(fit.front());
  note(fitted_, "SPLINE", id);
  g::CubicBSpline b;
  try {
    b = g::cad_fit_spline(fit, s.t0, s.t1);
  } catch (const std::invalid_argument& e) {
    fail(id, layer, ctx, std::string("bad spline data: no control points, and ") + e.what());
  }
  if (!points_.fits(point_estimate(b.control, tol))) throw g::PointLimitError(points_.limit());
  return g::flatten_nurbs(3, b.knots, b.control, {}, tol, points_);
}

}  // namespace kerf::formats::dxf
