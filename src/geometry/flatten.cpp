#include "geometry/flatten.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace kerf::geometry {
namespace {

constexpr double kPi = std::numbers::pi;
// Never fewer segments than this on a full turn, so tiny circles stay round in reports.
constexpr int kMinSegmentsPerTurn = 16;
// Segments n (at least one) and the n + 1 points taken from the budget, before any is stored:
// an absurd tolerance is refused there, not clamped into chords beyond it.
size_t counted(double n, PointBudget& budget) {
  n = std::max(n, 1.0);  // NaN stays NaN
  budget.take(n + 1);  // refuses NaN too
  return static_cast<size_t>(n);
}

size_t segments_for(double sweep, double step, PointBudget& budget) {
  const double turn_fraction = std::abs(sweep) / (2.0 * kPi);
  const double by_tol = std::ceil(std::abs(sweep) / step);
  const double by_min = std::ceil(turn_fraction * kMinSegmentsPerTurn);
  return counted(std::max(by_tol, by_min), budget);  // a NaN step stays NaN: refused
}

}  // namespace

double arc_step(double radius, double chord_tol) {
  if (radius <= chord_tol) return kPi / 2;
  return 2.0 * std::acos(1.0 - chord_tol / radius);
}

Polyline flatten_arc(Point centre, double radius, double start, double sweep, double chord_tol,
                     PointBudget& budget) {
  const size_t n = segments_for(sweep, arc_step(radius, chord_tol), budget);
  Polyline out;
  out.reserve(n + 1);
  for (size_t i = 0; i <= n; ++i) {
    const double a = start + sweep * static_cast<double>(i) / static_cast<double>(n);
    out.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
  return out;
}

Polyline flatten_ellipse(Point centre, Point major, double ratio, double t0, double t1,
                         double chord_tol, PointBudget& budget) {
  const double a = norm(major);
  const double b = std::abs(ratio) * a;
  const Point u = a > 0 ? (1.0 / a) * major : Point{1, 0};
  const Point v{-u.y, u.x};
  // In the parameter t the chord error is worst at the ends of the major axis, where it is
  // a * dt^2 / 8: the same step as a circle of the major radius.
  const size_t n = segments_for(t1 - t0, arc_step(std::max(a, 1e-12), chord_tol), budget);
  Polyline out;
  out.reserve(n + 1);
  for (size_t i = 0; i <= n; ++i) {
    const double t = t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(n);
    out.push_back(centre + (a * std::cos(t)) * u + (b * std::sin(t)) * v);
  }
  return out;
}

Polyline flatten_quadratic(Point p0, Point p1, Point p2, double chord_tol, PointBudget& budget) {
  // A quadratic's chord error with n uniform steps is |p0 - 2p1 + p2| / (4 n^2).
  const double dd = norm(p0 - 2.0 * p1 + p2);
  const size_t n = counted(std::ceil(std::sqrt(dd / (4.0 * chord_tol))), budget);
  Polyline out;
  out.reserve(n + 1);
  for (size_t i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n), s = 1.0 - t;
    out.push_back(s * s * p0 + 2.0 * s * t * p1 + t * t * p2);
  }
  return out;
}

Polyline flatten_cubic(Point p0, Point p1, Point p2, Point p3, double chord_tol,
                       PointBudget& budget) {
  // With L the larger second difference, n = sqrt(3 L / (4 tol)) uniform steps suffice.
  const double dd = std::max(norm(p0 - 2.0 * p1 + p2), norm(p1 - 2.0 * p2 + p3));
  const size_t n = counted(std::ceil(std::sqrt(0.75 * dd / chord_tol)), budget);
  Polyline out;
  out.reserve(n + 1);
  for (size_t i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n), s = 1.0 - t;
    out.push_back(s * s * s * p0 + 3.0 * s * s * t * p1 + 3.0 * s * t * t * p2 + t * t * t * p3);
  }
  return out;
}

namespace {

// De Boor evaluation of a rational B-spline in homogeneous coordinates.
struct Nurbs {
  int p;
  std::span<const double> U;
  std::span<const Point> P;
  std::span<const double> W;

  size_t span_of(double u) const {
    const size_t n = P.size() - 1;
    if (u >= U[n + 1]) return n;
    size_t lo = p, hi = n + 1;
    while (hi - lo > 1) {
      const size_t mid = (lo + hi) / 2;
      if (u < U[mid]) hi = mid; else lo = mid;
    }
    return lo;
  }

  Point at(double u) const {
    const size_t k = span_of(u);
    std::vector<double> x(p + 1), y(p + 1), w(p + 1);
    for (int j = 0; j <= p; ++j) {
      const size_t i = k - p + j;
      const double wi = W.empty() ? 1.0 : W[i];
      x[j] = P[i].x * wi;
      y[j] = P[i].y * wi;
      w[j] = wi;
    }
    for (int r = 1; r <= p; ++r) {
      for (int j = p; j >= r; --j) {
        const size_t i = k - p + j;
        const double denom = U[i + p - r + 1] - U[i];
        const double a = denom > 0 ? (u - U[i]) / denom : 0.0;
        x[j] = (1 - a) * x[j - 1] + a * x[j];
        y[j] = (1 - a) * y[j - 1] + a * y[j];
        w[j] = (1 - a) * w[j - 1] + a * w[j];
      }
    }
    return {x[p] / w[p], y[p] / w[p]};
  }
};

double distance_to_chord(Point p, Point a, Point b) {
  const Point d = b - a;
  const double len = norm(d);
  if (len == 0) return distance(p, a);
  return std::abs(cross(d, p - a)) / len;
}

void refine(const Nurbs& c, double u0, Point a, double u1, Point b, double tol, int depth,
            Polyline& out, PointBudget& budget) {
  const double um = 0.5 * (u0 + u1);
  const Point m = c.at(um);
  // Test two interior points as well as the middle, so an S-bend whose middle lies on
  // the chord is not mistaken for a straight piece.
  const Point q1 = c.at(0.75 * u0 + 0.25 * u1);
  const Point q3 = c.at(0.25 * u0 + 0.75 * u1);
  const double err = std::max({distance_to_chord(m, a, b), distance_to_chord(q1, a, b),
                               distance_to_chord(q3, a, b)});
  if (depth <= 0 || err <= tol) {
    budget.take(1);
    out.push_back(b);
    return;
  }
  refine(c, u0, a, um, m, tol, depth - 1, out, budget);
  refine(c, um, m, u1, b, tol, depth - 1, out, budget);
}

}  // namespace

Polyline flatten_nurbs(int degree, std::span<const double> knots, std::span<const Point> control,
                       std::span<const double> weights, double chord_tol, PointBudget& budget) {
  if (degree < 1) throw std::invalid_argument("spline degree must be at least 1");
  if (control.size() < static_cast<size_t>(degree) + 1)
    throw std::invalid_argument("spline has fewer control points than degree + 1");
  if (knots.size() != control.size() + degree + 1)
    throw std::invalid_argument("spline knot count is not control points + degree + 1");
  if (!weights.empty() && weights.size() != control.size())
    throw std::invalid_argument("spline weight count differs from control point count");
  for (size_t i = 1; i < knots.size(); ++i)
    if (knots[i] < knots[i - 1]) throw std::invalid_argument("spline knots decrease");
  for (double w : weights)
    if (!(w > 0)) throw std::invalid_argument("spline weight is not positive");

  const Nurbs c{degree, knots, control, weights};
  const double u_begin = knots[degree];
  const double u_end = knots[control.size()];
  budget.take(1);
  Polyline out{c.at(u_begin)};
  // Refine each non-empty knot span separately: a span is where the curve is smooth.
  for (size_t i = degree; i < control.size(); ++i) {
    const double u0 = std::max(knots[i], u_begin), u1 = std::min(knots[i + 1], u_end);
    if (u1 <= u0) continue;
    refine(c, u0, c.at(u0), u1, c.at(u1), chord_tol, 20, out, budget);
  }
  return out;
}

Polyline flatten_arc(Point centre, double radius, double start, double sweep, double chord_tol) {
  PointBudget own;
  return flatten_arc(centre, radius, start, sweep, chord_tol, own);
}

Polyline flatten_ellipse(Point centre, Point major, double ratio, double t0, double t1,
                         double chord_tol) {
  PointBudget own;
  return flatten_ellipse(centre, major, ratio, t0, t1, chord_tol, own);
}

Polyline flatten_quadratic(Point p0, Point p1, Point p2, double chord_tol) {
  PointBudget own;
  return flatten_quadratic(p0, p1, p2, chord_tol, own);
}

Polyline flatten_cubic(Point p0, Point p1, Point p2, Point p3, double chord_tol) {
  PointBudget own;
  return flatten_cubic(p0, p1, p2, p3, chord_tol, own);
}

Polyline flatten_nurbs(int degree, std::span<const double> knots, std::span<const Point> control,
                       std::span<const double> weights, double chord_tol) {
  PointBudget own;
  return flatten_nurbs(degree, knots, control, weights, chord_tol, own);
}

}  // namespace kerf::geometry
