// Arc length on a closed loop (a polyline whose first point is not repeated): its perimeter,
// the point at an arc length, and the stretch between two arc lengths. Shared by the plan
// report (geometry::Point) and kerf view (view::Xy), which cannot share a point type because
// kerf_view must not link the geometry library; so it is a template over any point type with
// double members x and y, brace-constructible as P{x, y}. It does NOT offset, resample or
// orient loops.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace kerf::exporters::loop_arc {

// Ends closer than this share of the perimeter count as equal (a whole loop or nothing).
inline constexpr double kEqualEndsShare = 1e-9;

template <class P>
double distance(const P& a, const P& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

template <class P>
double perimeter(const std::vector<P>& loop) {
  double len = 0.0;
  for (size_t i = 0; i < loop.size(); ++i) len += distance(loop[i], loop[(i + 1) % loop.size()]);
  return len;
}

// The point at arc length s from the first vertex, wrapping both ways.
template <class P>
P point_at(const std::vector<P>& loop, double s) {
  if (loop.empty()) return P{0.0, 0.0};
  const double per = perimeter(loop);
  if (per <= 0.0) return loop.front();
  s = std::fmod(s, per);
  if (s < 0.0) s += per;
  for (size_t i = 0; i < loop.size(); ++i) {
    const P a = loop[i], b = loop[(i + 1) % loop.size()];
    const double d = distance(a, b);
    if (s <= d && d > 0.0) return P{a.x + (s / d) * (b.x - a.x), a.y + (s / d) * (b.y - a.y)};
    s -= d;
  }
  return loop.front();
}

// The loop from s0 to s1 with both ends on it (s1 < s0 wraps past the first vertex). Equal
// ends give the whole loop when `length` (the section's own, mm) is over half the perimeter,
// else the two equal end points. Empty for a loop of fewer than two points or no length.
template <class P>
std::vector<P> stretch(const std::vector<P>& loop, double s0, double s1, double length) {
  std::vector<P> out;
  if (loop.size() < 2) return out;
  const double per = perimeter(loop);
  if (per <= 0.0) return out;
  const auto wrap = [per](double s) {
    s = std::fmod(s, per);
    return s < 0.0 ? s + per : s;
  };
  s0 = wrap(s0);
  double span = wrap(s1) - s0;
  if (span < 0.0) span += per;
  if (span <= kEqualEndsShare * per) span = length > 0.5 * per ? per : 0.0;
  out.push_back(point_at(loop, s0));
  // The vertices strictly inside (s0, s0 + span), twice round at most.
  double acc = 0.0;
  const size_t n = loop.size();
  for (size_t k = 0; k < 2 * n && acc < s0 + span; ++k) {
    const P a = loop[k % n], b = loop[(k + 1) % n];
    const double next = acc + distance(a, b);
    if (next > s0 && next < s0 + span) out.push_back(b);
    acc = next;
  }
  out.push_back(point_at(loop, s0 + span));
  return out;
}

}  // namespace kerf::exporters::loop_arc
