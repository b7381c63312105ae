// Arc length on a closed loop (a polyline whose first point is not repeated): its perimeter,
// the point at an arc length, and the stretch between two arc lengths. Shared by the plan
// report (geometry::Point) and kerf view (view::Xy), which cannot share a point type because
// kerf_view must not link the geometry library; so it is a template over any point type with
// double members x and y, brace-constructible as P{x, y}. It does NOT offset, resample or
// orient loops.
//
// Use: ArcTable<P> arc(loop) once per loop (O(n): the running length at every vertex), then
// arc.point_at(s) and arc.stretch(s0, s1, length) as often as needed (O(log n) to find the
// place, plus the points returned). The free functions build a table for one query: fine for
// a few, not for one per section of a large loop.
#pragma once

#include <algorithm>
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
class ArcTable {
 public:
  // The loop must outlive the table.
  explicit ArcTable(const std::vector<P>& loop) : loop_(&loop), at_(loop.size() + 1, 0.0) {
    const size_t n = loop.size();
    for (size_t i = 0; i < n; ++i) at_[i + 1] = at_[i] + distance(loop[i], loop[(i + 1) % n]);
  }

  double perimeter() const { return at_.back(); }

  // The point at arc length s from the first vertex, wrapping both ways.
  P point_at(double s) const {
    const std::vector<P>& loop = *loop_;
    if (loop.empty()) return P{0.0, 0.0};
    const double per = perimeter();
    if (per <= 0.0) return loop.front();
    s = wrap(s);
    // The first edge that ends at or past s and has a length.
    size_t i = static_cast<size_t>(std::lower_bound(at_.begin() + 1, at_.end(), s) - at_.begin()) - 1;
    const size_t n = loop.size();
    while (i < n && !(at_[i + 1] > at_[i])) ++i;
    if (i >= n) return loop.front();
    const P a = loop[i], b = loop[(i + 1) % n];
    const double d = distance(a, b);
    const double t = std::clamp(s - at_[i], 0.0, d);
    return P{a.x + (t / d) * (b.x - a.x), a.y + (t / d) * (b.y - a.y)};
  }

  // The loop from s0 to s1 with both ends on it (s1 < s0 wraps past the first vertex). Equal
  // ends give the whole loop when `length` (the section's own, mm) is over half the
  // perimeter, else the two equal end points. Empty for a loop of fewer than two points or
  // no length.
  std::vector<P> stretch(double s0, double s1, double length) const {
    std::vector<P> out;
    const std::vector<P>& loop = *loop_;
    if (loop.size() < 2) return out;
    const double per = perimeter();
    if (per <= 0.0) return out;
    s0 = wrap(s0);
    double span = wrap(s1) - s0;
    if (span < 0.0) span += per;
    if (span <= kEqualEndsShare * per) span = length > 0.5 * per ? per : 0.0;
    const double end = s0 + span;
    out.push_back(point_at(s0));
    // The vertices strictly inside (s0, end), twice round at most: vertex j (1 <= j <= 2n)
    // lies at at_[j] on the first round, per + at_[j - n] on the second.
    const size_t n = loop.size();
    const auto along = [&](size_t j) { return j <= n ? at_[j] : per + at_[j - n]; };
    size_t lo = 1, hi = 2 * n + 1;  // the first j with along(j) > s0
    while (lo < hi) {
      const size_t mid = lo + (hi - lo) / 2;
      if (along(mid) > s0) hi = mid;
      else lo = mid + 1;
    }
    for (size_t j = lo; j <= 2 * n && along(j) < end; ++j) out.push_back(loop[j % n]);
    out.push_back(point_at(end));
    return out;
  }

 private:
  double wrap(double s) const {
    s = std::fmod(s, perimeter());
    return s < 0.0 ? s + perimeter() : s;
  }

  const std::vector<P>* loop_;
  std::vector<double> at_;  // at_[i]: arc length from vertex 0 to vertex i; at_[n]: perimeter
};

template <class P>
double perimeter(const std::vector<P>& loop) {
  return ArcTable<P>(loop).perimeter();
}

template <class P>
P point_at(const std::vector<P>& loop, double s) {
  return ArcTable<P>(loop).point_at(s);
}

template <class P>
std::vector<P> stretch(const std::vector<P>& loop, double s0, double s1, double length) {
  return ArcTable<P>(loop).stretch(s0, s1, length);
}

}  // namespace kerf::exporters::loop_arc
