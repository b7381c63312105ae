// The checker's own kerf offset (kerf_line.hpp).
#include "check/kerf_line.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::check::detail {
namespace {

// A raw sample this much nearer the drawing than the offset is off L. Distances from a moved
// edge to its own edge, and from a trimmed end to the neighbour's edge, are exact to ~1e-12
// mm; a real overlap or a narrow feature is nearer by far more (pinned by the KerfLine tests
// in tests/check/kerf_line_test.cpp).
constexpr double kOffLineSlack = 1e-6;  // mm

Point right_normal(Point a, Point b) {
  const Point d = b - a;
  const double len = geometry::norm(d);
  return len > 0.0 ? Point{d.y / len, -d.x / len} : Point{0.0, 0.0};
}

// The signed turn at each vertex (left positive), from the edge arriving to the one leaving.
std::vector<double> turns(const geometry::Polyline& loop) {
  const size_t n = loop.size();
  std::vector<double> t(n);
  for (size_t i = 0; i < n; ++i) {
    const Point din = loop[i] - loop[(i + n - 1) % n], dout = loop[(i + 1) % n] - loop[i];
    t[i] = std::atan2(geometry::cross(din, dout), geometry::dot(din, dout));
  }
  return t;
}

// How far a moved edge overlaps its neighbour's at a right turn: there the two meet at
// offset * tan(|turn| / 2) from the moved vertex. None at a left turn (an arc joins them).
double trim(double offset, double turn) { return turn < 0.0 ? offset * std::tan(-0.5 * turn) : 0.0; }

// The raw offset curve of one closed loop, sampled at most `step` apart: each moved edge
// trimmed where it meets its neighbour at a right turn, an arc round each left turn.
std::vector<Point> raw_samples(const geometry::Polyline& loop, double offset, double step) {
  std::vector<Point> q;
  const size_t n = loop.size();
  const std::vector<double> turn = turns(loop);
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    const Point a = loop[i], b = loop[j];
    const double len = geometry::distance(a, b);
    const Point na = right_normal(a, b);
    const double t0 = trim(offset, turn[i]), t1 = trim(offset, turn[j]);
    if (len > 0.0 && t0 + t1 < len) {
      const Point u = (1.0 / len) * (b - a);
      const Point s0 = a + offset * na + t0 * u, s1 = b + offset * na - t1 * u;
      const size_t m = std::max<size_t>(1, static_cast<size_t>(std::ceil((len - t0 - t1) / step)));
      for (size_t k = 0; k < m; ++k) q.push_back(s0 + (static_cast<double>(k) / static_cast<double>(m)) * (s1 - s0));
    }
    if (offset <= 0.0 || turn[j] <= 0.0) continue;
    const size_t k = static_cast<size_t>(std::ceil(offset * turn[j] / step));
    const double phi = std::atan2(na.y, na.x);
    for (size_t s = 0; s < k; ++s) {
      const double f = phi + turn[j] * static_cast<double>(s) / static_cast<double>(k);
      q.push_back(b + offset * Point{std::cos(f), std::sin(f)});
    }
  }
  return q;
}

}  // namespace

std::vector<std::vector<KerfLineSample>> kerf_line(const geometry::Outline& target, const Material& material,
                                                   double offset, double step) {
  std::vector<std::vector<KerfLineSample>> out;
  for (const geometry::Loop& loop : target.loops) {
    const std::vector<Point> q = raw_samples(loop.points, offset, step);
    const size_t n = q.size();
    std::vector<KerfLineSample> line;
    line.reserve(n);
    for (size_t k = 0; k < n; ++k) {
      if (offset > 0.0 && material.grid().nearest(q[k], offset - kOffLineSlack)) continue;
      const double w = 0.5 * (geometry::distance(q[(k + n - 1) % n], q[k]) + geometry::distance(q[k], q[(k + 1) % n]));
      line.push_back({q[k], w});
    }
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace kerf::check::detail
