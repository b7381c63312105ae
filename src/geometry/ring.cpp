#include "geometry/ring.hpp"

#include <cmath>

namespace kerf::geometry {

double signed_area(const Polyline& ring) {
  const size_t n = ring.size();
  if (n < 3) return 0.0;
  // Shoelace about the first point keeps precision for drawings far from the origin.
  const Point o = ring[0];
  double twice = 0.0;
  for (size_t i = 1; i + 1 < n; ++i) twice += cross(ring[i] - o, ring[i + 1] - o);
  return 0.5 * twice;
}

double perimeter(const Polyline& ring) {
  const size_t n = ring.size();
  if (n < 2) return 0.0;
  double len = 0.0;
  for (size_t i = 0; i < n; ++i) len += distance(ring[i], ring[(i + 1) % n]);
  return len;
}

BBox bounding_box(const Polyline& ring) {
  BBox b;
  for (Point p : ring) b.add(p);
  return b;
}

bool point_in_ring(const Polyline& ring, Point p) {
  bool inside = false;
  const size_t n = ring.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

namespace {

// distance(a, b) > eps, without the hypot where one coordinate already differs by more: hypot
// is never below |dx| or |dy| (it rounds faithfully), so the answer is the same. A NaN in the
// other coordinate makes hypot NaN: left to it.
bool farther_than(Point a, Point b, double eps) {
  const double dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
  if ((dx > eps && !std::isnan(dy)) || (dy > eps && !std::isnan(dx))) return true;
  return distance(a, b) > eps;
}

}  // namespace

// In place: the kept points move forward over the dropped ones.
void remove_duplicate_points(Polyline& ring, double eps) {
  size_t kept = 0;
  for (size_t i = 0; i < ring.size(); ++i)
    if (kept == 0 || farther_than(ring[kept - 1], ring[i], eps)) ring[kept++] = ring[i];
  ring.resize(kept);
  while (ring.size() > 1 && !farther_than(ring.back(), ring.front(), eps)) ring.pop_back();
}

}  // namespace kerf::geometry
