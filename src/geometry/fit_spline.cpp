#include "geometry/fit_spline.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <unsupported/Eigen/Splines>

#include <cmath>
#include <stdexcept>

namespace kerf::geometry {
namespace {

using BasisSpline = Eigen::Spline<double, 2, 3>;

// The 5-point tangent estimate at end point k (0 or n-1), with the extrapolated differences
// q(-1), q(0), q(n), q(n+1) of P&T 9.3.4; q(k) = p[k] - p[k-1].
Point five_point_tangent(const Polyline& p, bool at_start) {
  const size_t n = p.size();
  auto d = [&](size_t k) { return p[k] - p[k - 1]; };  // 1 <= k <= n-1
  Point qm1, q0, q1, q2;  // the four differences around the end, in the formula's order
  if (at_start) {
    q1 = d(1);
    q2 = d(2);
    q0 = 2.0 * q1 - q2;
    qm1 = 2.0 * q0 - q1;
  } else {
    // Around k = n-1: q(n-2), q(n-1), q(n), q(n+1).
    qm1 = d(n - 2);
    q0 = d(n - 1);
    q1 = 2.0 * q0 - qm1;
    q2 = 2.0 * q1 - q0;
  }
  const double v1 = std::abs(cross(qm1, q0)), v2 = std::abs(cross(q1, q2));
  // Collinear ends: no corner to weigh against, take the mean (P&T's convention).
  const double alpha = v1 + v2 > 0 ? v1 / (v1 + v2) : 0.5;
  return (1.0 - alpha) * q0 + alpha * q1;
}

std::optional<Point> direction(std::optional<Point> t) {
  if (!t) return std::nullopt;
  const double l = norm(*t);
  if (!(l > 0) || !std::isfinite(l)) return std::nullopt;
  return (1.0 / l) * *t;
}

}  // namespace

CubicBSpline cad_fit_spline(std::span<const Point> fit, std::optional<Point> start_tangent,
                            std::optional<Point> end_tangent) {
  Polyline p;
  for (Point q : fit)
    if (p.empty() || !(q == p.back())) p.push_back(q);
  const size_t n = p.size();
  if (n < 2) throw std::invalid_argument("a fit-point spline needs two distinct points");
  std::optional<Point> t0 = direction(start_tangent), t1 = direction(end_tangent);
  if (n == 2) {  // the 5-point estimate needs three points: the chord is the tangent
    if (!t0) t0 = direction(p[1] - p[0]);
    if (!t1) t1 = direction(p[1] - p[0]);
  }
  if (!t0) t0 = direction(five_point_tangent(p, true));
  if (!t1) t1 = direction(five_point_tangent(p, false));
  if (!t0 || !t1) throw std::invalid_argument("a fit-point spline folds back onto itself at an end");

  std::vector<double> t(n, 0.0);
  for (size_t i = 1; i < n; ++i) t[i] = t[i - 1] + distance(p[i - 1], p[i]);
  const double total = t[n - 1];
  for (double& v : t) v /= total;
  t[n - 1] = 1.0;

  CubicBSpline s;
  s.knots.assign(4, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) s.knots.push_back(t[i]);
  s.knots.insert(s.knots.end(), 4, 1.0);
  const size_t m = n + 2;  // control points

  // Rows: p0, the start derivative, p1 .. p(n-2), the end derivative, p(n-1).
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs(m, 2);
  auto put = [&](size_t row, Point v) { rhs(static_cast<Eigen::Index>(row), 0) = v.x, rhs(static_cast<Eigen::Index>(row), 1) = v.y; };
  auto entry = [&](size_t r, size_t c, double v) {
    entries.emplace_back(static_cast<int>(r), static_cast<int>(c), v);
  };
  entry(0, 0, 1.0);
  put(0, p[0]);
  entry(1, 0, -1.0);
  entry(1, 1, 1.0);
  put(1, (total * s.knots[4] / 3.0) * *t0);
  const Eigen::Map<const Eigen::Array<double, 1, Eigen::Dynamic>> knots(
      s.knots.data(), static_cast<Eigen::Index>(s.knots.size()));
  const BasisSpline::KnotVectorType knot_vector = knots;
  for (size_t i = 1; i + 1 < n; ++i) {
    const auto span = static_cast<size_t>(BasisSpline::Span(t[i], 3, knot_vector));
    const auto basis = BasisSpline::BasisFunctions(t[i], 3, knot_vector);
    for (size_t j = 0; j < 4; ++j) entry(i + 1, span - 3 + j, basis(static_cast<Eigen::Index>(j)));
    put(i + 1, p[i]);
  }
  entry(m - 2, m - 2, -1.0);
  entry(m - 2, m - 1, 1.0);
  put(m - 2, (total * (1.0 - s.knots[s.knots.size() - 5]) / 3.0) * *t1);
  entry(m - 1, m - 1, 1.0);
  put(m - 1, p[n - 1]);

  Eigen::SparseMatrix<double> a(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  if (lu.info() != Eigen::Success) throw std::invalid_argument("the fit points give a singular spline system");
  const Eigen::MatrixX2d x = lu.solve(rhs);
  for (Eigen::Index i = 0; i < x.rows(); ++i) s.control.push_back({x(i, 0), x(i, 1)});
  return s;
}

}  // namespace kerf::geometry
