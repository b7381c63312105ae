#include "geometry/outline.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "geometry/cgal/crossings.hpp"
#include "geometry/ring.hpp"

namespace kerf::geometry {
namespace {

std::string loop_name(size_t index, const std::string& origin) {
  std::string s = "loop " + std::to_string(index + 1);
  if (!origin.empty()) s += " (" + origin + ")";
  return s;
}

std::string describe(const std::string& where, const std::string& reason, Point at) {
  std::ostringstream s;
  s.precision(6);
  s << where << ": " << reason << " at (" << at.x << ", " << at.y << ") mm";
  return s.str();
}

}  // namespace

GeometryError::GeometryError(std::string where, std::string reason, Point at)
    : std::runtime_error(describe(where, reason, at)),
      where_(std::move(where)),
      reason_(std::move(reason)),
      at_(at) {}

BBox Outline::bbox() const {
  BBox b;
  for (const Loop& l : loops) b.add(bounding_box(l.points));
  return b;
}

Outline build_outline(std::vector<SourceLoop> sources, const Tolerances& tol, CrossingCheck crossings) {
  const double merge_eps = geometry::merge_eps(tol);

  Outline out;
  out.loops.reserve(sources.size());
  for (size_t i = 0; i < sources.size(); ++i) {
    SourceLoop& s = sources[i];
    for (Point p : s.points) {
      if (!is_finite(p))
        throw GeometryError(loop_name(i, s.origin), "coordinate is not a finite number", p);
      if (std::abs(p.x) > tol.max_coordinate || std::abs(p.y) > tol.max_coordinate)
        throw GeometryError(loop_name(i, s.origin), "coordinate is absurdly large", p);
    }
    remove_duplicate_points(s.points, merge_eps);
    if (s.points.size() < 3)
      throw GeometryError(loop_name(i, s.origin), "loop has fewer than three distinct points",
                          s.points.empty() ? Point{} : s.points.front());
    Loop loop;
    loop.points = std::move(s.points);
    loop.origin = std::move(s.origin);
    out.loops.push_back(std::move(loop));
  }

  std::vector<const Polyline*> rings;
  if (crossings == CrossingCheck::Run)
    for (const Loop& l : out.loops) rings.push_back(&l.points);
  if (auto c = cgal::find_crossing(rings)) {
    const Loop& a = out.loops[c->loop_a];
    if (c->loop_a == c->loop_b)
      throw GeometryError(loop_name(c->loop_a, a.origin), "loop intersects itself", c->at);
    const Loop& b = out.loops[c->loop_b];
    throw GeometryError(loop_name(c->loop_a, a.origin),
                        "crosses or touches " + loop_name(c->loop_b, b.origin), c->at);
  }

  // After the crossing test, so a bow tie is reported as crossing, not as empty.
  for (size_t i = 0; i < out.loops.size(); ++i) {
    const Loop& l = out.loops[i];
    if (std::abs(signed_area(l.points)) <= merge_eps * perimeter(l.points))
      throw GeometryError(loop_name(i, l.origin), "loop encloses no area", l.points.front());
  }

  // Nesting: loops do not cross, so one vertex decides containment.
  const size_t n = out.loops.size();
  std::vector<BBox> boxes(n);
  std::vector<double> areas(n);
  for (size_t i = 0; i < n; ++i) {
    boxes[i] = bounding_box(out.loops[i].points);
    areas[i] = std::abs(signed_area(out.loops[i].points));
  }
  for (size_t i = 0; i < n; ++i) {
    const Point probe = out.loops[i].points.front();
    for (size_t j = 0; j < n; ++j) {
      if (i == j || areas[j] <= areas[i] || !boxes[j].contains(boxes[i])) continue;
      if (!point_in_ring(out.loops[j].points, probe)) continue;
      ++out.loops[i].depth;
      const int p = out.loops[i].parent;
      if (p < 0 || areas[j] < areas[p]) out.loops[i].parent = static_cast<int>(j);
    }
  }

  // Orientation and parts, outer boundaries in input order.
  for (size_t i = 0; i < n; ++i) {
    Loop& l = out.loops[i];
    const bool ccw = signed_area(l.points) > 0;
    if (ccw == l.is_hole()) std::reverse(l.points.begin(), l.points.end());
    if (!l.is_hole()) {
      l.part = static_cast<int>(out.parts.size());
      out.parts.push_back({static_cast<int>(i), {}});
    }
  }
  for (size_t i = 0; i < n; ++i) {
    Loop& l = out.loops[i];
    if (!l.is_hole()) continue;
    l.part = out.loops[l.parent].part;
    out.parts[l.part].holes.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace kerf::geometry
