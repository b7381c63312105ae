// The checker's own kerf offset (kerf_line.hpp).
#include "check/kerf_line.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::check::detail {
namespace {

// A raw sample this much nearer the drawing than the offset is off L. Distances from a moved
// edge to its own edge are exact to ~1e-12 mm; a real overlap or a narrow feature is nearer by
// far more (pinned by KerfLine tests in tests/check/kerf_line_test.cpp).
constexpr double kOffLineSlack = 1e-6;  // mm

Point right_normal(Point a, Point b) {
  const Point d = b - a;
  const double len = geometry::norm(d);
  return len > 0.0 ? Point{d.y / len, -d.x / len} : Point{0.0, 0.0};
}

// The raw offset curve of one closed loop, sampled at most `step` apart.
std::vector<Point> raw_samples(const geometry::Polyline& loop, double offset, double step) {
  std::vector<Point> q;
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i) {
    const Point a = loop[i], b = loop[(i + 1) % n], c = loop[(i + 2) % n];
    const Point na = right_normal(a, b), nb = right_normal(b, c);
    const Point a1 = a + offset * na, b1 = b + offset * na;
    const size_t m = std::max<size_t>(1, static_cast<size_t>(std::ceil(geometry::distance(a1, b1) / step)));
    for (size_t j = 0; j < m; ++j) q.push_back(a1 + (static_cast<double>(j) / static_cast<double>(m)) * (b1 - a1));
    const double turn = std::atan2(geometry::cross(na, nb), geometry::dot(na, nb));
    if (offset <= 0.0 || turn <= 0.0) continue;  // a right turn: the moved edges overlap instead
    const size_t k = static_cast<size_t>(std::ceil(offset * turn / step));
    const double phi = std::atan2(na.y, na.x);
    for (size_t j = 0; j < k; ++j) {
      const double f = phi + turn * static_cast<double>(j) / static_cast<double>(k);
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
