#include "planner/waste_map.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/cgal/segment_tree.hpp"

namespace kerf::planner {

using geometry::Point;
using geometry::cgal::Segment;

WasteMap::WasteMap(const geometry::Outline& target, double tol) : tol_(tol) {
  std::vector<Segment> segs;
  for (const geometry::Loop& loop : target.loops) {
    const size_t n = loop.points.size(), first = segs.size();
    for (size_t i = 0; i < n; ++i) {
      segs.push_back({loop.points[i], loop.points[(i + 1) % n]});
      edges_.push_back({first + (i + n - 1) % n, first + (i + 1) % n});
    }
  }
  tree_ = std::make_unique<geometry::cgal::SegmentTree>(std::move(segs));
}

WasteMap::~WasteMap() = default;
WasteMap::WasteMap(WasteMap&&) noexcept = default;

double WasteMap::clearance(Point q) const {
  if (tree_->empty()) return INFINITY;
  return tree_->nearest(q).distance;
}

double WasteMap::depth(Point q) const {
  if (tree_->empty()) return -INFINITY;
  const auto hit = tree_->nearest(q);
  if (hit.distance == 0.0) return 0.0;
  const auto& segs = tree_->segments();
  const Segment& s = segs[hit.index];
  // Material lies left of every edge (outer loops CCW, holes CW). Near a vertex the side
  // is decided by both edges meeting there: convex corners need both, reflex either.
  auto left_of = [&](const Segment& e) { return geometry::cross(e.b - e.a, q - e.a) > 0; };
  const double eps = 1e-12 * (1.0 + geometry::norm(s.b - s.a));
  bool inside;
  if (geometry::distance(hit.point, s.a) <= eps || geometry::distance(hit.point, s.b) <= eps) {
    const bool at_start = geometry::distance(hit.point, s.a) <= geometry::distance(hit.point, s.b);
    const Segment& in = at_start ? segs[edges_[hit.index].prev] : s;
    const Segment& out = at_start ? s : segs[edges_[hit.index].next];
    const bool convex = geometry::cross(in.b - in.a, out.b - out.a) > 0;
    inside = convex ? (left_of(in) && left_of(out)) : (left_of(in) || left_of(out));
  } else {
    inside = left_of(s);
  }
  return inside ? hit.distance : -hit.distance;
}

bool WasteMap::segment_in_waste(Point a, Point b) const {
  if (tree_->empty()) return true;
  // Split [a, b] where it meets the boundary; each piece lies on one side, so its midpoint
  // decides. Contacts closer than tol to an end do not split (paths start and end on L).
  const Point d = b - a;
  const double len2 = geometry::dot(d, d);
  std::vector<double> cuts{0.0, 1.0};
  if (len2 > 0) {
    for (size_t k : tree_->intersected(a, b)) {
      const Segment& e = tree_->segments()[k];
      const Point f = e.b - e.a;
      const double den = geometry::cross(d, f);
      if (std::abs(den) > 1e-12 * std::sqrt(len2 * geometry::dot(f, f))) {
        const double t = geometry::cross(e.a - a, f) / den;
        cuts.push_back(std::clamp(t, 0.0, 1.0));
      } else {
        // Collinear overlap: project the edge's ends.
        cuts.push_back(std::clamp(geometry::dot(e.a - a, d) / len2, 0.0, 1.0));
        cuts.push_back(std::clamp(geometry::dot(e.b - a, d) / len2, 0.0, 1.0));
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] <= 0) continue;
    const Point m = a + (0.5 * (cuts[i] + cuts[i + 1])) * d;
    if (depth(m) > tol_) return false;
  }
  return depth(a) <= tol_ && depth(b) <= tol_;
}

// A point in waste at clearance c has no boundary within c: every chord with both ends
// inside that disc lies in waste (the disc is convex), so one nearest-edge query passes a
// whole run of chords, and the exact segment test is left for chords near the boundary.
// The same answer as testing every chord; far fewer queries on paths through open waste
// (docs/performance.md). kClearanceShrink keeps the disc inside the query's rounding.
constexpr double kClearanceShrink = 1.0 - 1e-9;

bool WasteMap::polyline_in_waste(const std::vector<Point>& pts) const {
  size_t i = 1;
  while (i < pts.size()) {
    const Point from = pts[i - 1];
    const double r = -depth(from) * kClearanceShrink;
    size_t j = i;
    while (r > 0 && j < pts.size() && geometry::distance(from, pts[j]) < r) ++j;
    if (j > i) {
      i = j;  // chords up to pts[j - 1] are in the disc; go on from pts[j - 1]
      continue;
    }
    if (!segment_in_waste(from, pts[i])) return false;
    ++i;
  }
  return true;
}

bool WasteMap::path_in_waste(const DubinsPath& path) const {
  // Most candidates that fail go deep into material: a few dozen point probes reject them
  // before the fine test, whose chords stay within tol/2 of the arcs.
  const double coarse_step = std::max(path.length / 32.0, 1.0);
  for (const auto& p : sample(path, coarse_step)) {
    if (depth(p.p) > tol_) return false;
  }
  const auto poses = sample(path, 50.0, 0.5 * tol_);
  std::vector<Point> pts;
  pts.reserve(poses.size());
  for (const auto& p : poses) pts.push_back(p.p);
  return polyline_in_waste(pts);
}

}  // namespace kerf::planner
