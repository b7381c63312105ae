#include "planner/edge_index.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;
using geometry::cgal::NearestSegment;
using geometry::cgal::Segment;
using K = CGAL::Simple_cartesian<double>;

// SegmentTree's segments live in the plane z = 0 of CGAL's 3-D kernel: the same lift here,
// so the crossing predicate sees the same coordinates.
K::Point_3 lift(Point p) { return {p.x, p.y, 0.0}; }

// CGAL's Construct_projected_point_3 for a segment (source if the projection falls before
// it, target if after, else the projection on the supporting line), with the z terms, which
// are 0 * 0, left out: adding +0 changes no sum that is compared or divided here.
Point project(Point a, Point b, Point q) {
  if (a == b) return a;
  const Point d = b - a;
  if (d.x * (q.x - a.x) + d.y * (q.y - a.y) <= 0) return a;
  if (d.x * (q.x - b.x) + d.y * (q.y - b.y) >= 0) return b;
  const double dpx = q.x - a.x, dpy = q.y - a.y;
  const double lambda = (d.x * dpx + d.y * dpy) / (d.x * d.x + d.y * d.y);
  return {a.x + lambda * d.x, a.y + lambda * d.y};
}

double squared(Point a, Point b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// Whether the box [x0, x1] x [y0, y1] (which overlaps the query's own box) may meet the line
// through a along d: false only when all four corners lie clearly on one side of it. The
// margin is far above the rounding of the cross products, so a box the segment touches, by
// CGAL's predicate or exactly, is never left out.
bool line_may_meet(Point a, Point d, double x0, double y0, double x1, double y1) {
  const double ex = std::max(std::abs(x0 - a.x), std::abs(x1 - a.x)), ey = std::max(std::abs(y0 - a.y), std::abs(y1 - a.y));
  const double margin = 1e-9 * (std::abs(d.x) * ey + std::abs(d.y) * ex);
  const double f00 = d.x * (y0 - a.y) - d.y * (x0 - a.x), f10 = d.x * (y0 - a.y) - d.y * (x1 - a.x);
  const double f01 = d.x * (y1 - a.y) - d.y * (x0 - a.x), f11 = d.x * (y1 - a.y) - d.y * (x1 - a.x);
  const double lo = std::min(std::min(f00, f10), std::min(f01, f11));
  const double hi = std::max(std::max(f00, f10), std::max(f01, f11));
  return lo <= margin && hi >= -margin;
}

}  // namespace

EdgeIndex::EdgeIndex(std::vector<Segment> segments) : segments_(std::move(segments)) {
  if (segments_.empty()) return;
  std::vector<uint32_t> order(segments_.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  nodes_.reserve(2 * (segments_.size() / tuning::kEdgeIndexLeafSize + 1));
  nodes_.push_back({});
  build(0, 0, static_cast<uint32_t>(order.size()), order);
  items_.reserve(order.size());
  for (uint32_t i : order) items_.push_back({segments_[i].a, segments_[i].b, i});
}

// Splits at the median centre along the longer side of the centres' box, down to leaves of
// at most kEdgeIndexLeafSize segments.
void EdgeIndex::build(uint32_t node, uint32_t begin, uint32_t end, std::vector<uint32_t>& order) {
  geometry::BBox box, centres;
  for (uint32_t k = begin; k < end; ++k) {
    const Segment& s = segments_[order[k]];
    box.add(s.a);
    box.add(s.b);
    centres.add(0.5 * (s.a + s.b));
  }
  nodes_[node] = {box.xmin, box.ymin, box.xmax, box.ymax, begin, end, 0};
  if (end - begin <= tuning::kEdgeIndexLeafSize) return;
  const bool along_x = centres.xmax - centres.xmin >= centres.ymax - centres.ymin;
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&](uint32_t i, uint32_t j) {
    const Segment &s = segments_[i], &t = segments_[j];
    const double ci = along_x ? s.a.x + s.b.x : s.a.y + s.b.y, cj = along_x ? t.a.x + t.b.x : t.a.y + t.b.y;
    return ci < cj || (ci == cj && i < j);
  });
  const auto child = static_cast<uint32_t>(nodes_.size());
  nodes_[node].child = child;
  nodes_.push_back({});
  nodes_.push_back({});
  build(child, begin, mid, order);
  build(child + 1, mid, end, order);
}

NearestSegment EdgeIndex::nearest(Point q) const {
  auto box_distance = [&q](const Node& n) {
    const double dx = q.x < n.x0 ? n.x0 - q.x : (q.x > n.x1 ? q.x - n.x1 : 0.0);
    const double dy = q.y < n.y0 ? n.y0 - q.y : (q.y > n.y1 ? q.y - n.y1 : 0.0);
    return dx * dx + dy * dy;
  };
  double best = std::numeric_limits<double>::infinity();
  Point best_point{};
  uint32_t best_index = 0;
  struct Entry {
    uint32_t node;
    double d;
  };
  Entry stack[128];  // depth is log2(segments / leaf size) + 1: far below this
  int top = 0;
  stack[top++] = {0, box_distance(nodes_[0])};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d >= best) continue;
    const Node& n = nodes_[e.node];
    if (n.child == 0) {
      for (uint32_t k = n.begin; k < n.end; ++k) {
        const Item& it = items_[k];
        const Point p = project(it.a, it.b, q);
        const double d = squared(q, p);
        if (d < best) {
          best = d;
          best_point = p;
          best_index = it.index;
        }
      }
      continue;
    }
    const double dl = box_distance(nodes_[n.child]), dr = box_distance(nodes_[n.child + 1]);
    // The nearer child goes on top, so it is searched first and shrinks `best` for the other.
    if (dl <= dr) {
      if (dr < best) stack[top++] = {n.child + 1, dr};
      stack[top++] = {n.child, dl};
    } else {
      if (dl < best) stack[top++] = {n.child, dl};
      stack[top++] = {n.child + 1, dr};
    }
  }
  NearestSegment out;
  out.index = best_index;
  out.point = best_point;
  out.distance = geometry::distance(q, best_point);
  return out;
}

std::vector<size_t> EdgeIndex::intersected(Point a, Point b) const {
  std::vector<size_t> out;
  if (empty()) return out;
  // As SegmentTree: a degenerate query is a segment a hair long.
  const Point b2 = a == b ? a + Point{1e-9, 0} : b;
  const K::Segment_3 query(lift(a), lift(b2));
  const double x0 = std::min(a.x, b2.x), x1 = std::max(a.x, b2.x);
  const double y0 = std::min(a.y, b2.y), y1 = std::max(a.y, b2.y);
  const Point d = b2 - a;
  const auto do_intersect = K().do_intersect_3_object();
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.x0 > x1 || n.x1 < x0 || n.y0 > y1 || n.y1 < y0 || !line_may_meet(a, d, n.x0, n.y0, n.x1, n.y1)) continue;
    if (n.child != 0) {
      stack[top++] = n.child;
      stack[top++] = n.child + 1;
      continue;
    }
    for (uint32_t k = n.begin; k < n.end; ++k) {
      const Item& it = items_[k];
      const double sx0 = std::min(it.a.x, it.b.x), sx1 = std::max(it.a.x, it.b.x);
      const double sy0 = std::min(it.a.y, it.b.y), sy1 = std::max(it.a.y, it.b.y);
      if (sx1 < x0 || sx0 > x1 || sy1 < y0 || sy0 > y1 || !line_may_meet(a, d, sx0, sy0, sx1, sy1)) continue;
      if (do_intersect(query, K::Segment_3(lift(it.a), lift(it.b)))) out.push_back(it.index);
    }
  }
  return out;
}

}  // namespace kerf::planner
