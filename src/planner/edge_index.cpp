#include "planner/edge_index.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

// The float at or below v, and at or above it (beyond float's range: its largest value or
// an infinity, never an out-of-range conversion).
constexpr double kFloatMax = std::numeric_limits<float>::max();
constexpr float kFloatInf = std::numeric_limits<float>::infinity();
float down(double v) {
  if (v > kFloatMax) return std::numeric_limits<float>::max();
  if (v < -kFloatMax) return -kFloatInf;
  const auto f = static_cast<float>(v);
  return static_cast<double>(f) > v ? std::nextafter(f, -kFloatInf) : f;
}
float up(double v) {
  if (v > kFloatMax) return kFloatInf;
  if (v < -kFloatMax) return -std::numeric_limits<float>::max();
  const auto f = static_cast<float>(v);
  return static_cast<double>(f) < v ? std::nextafter(f, kFloatInf) : f;
}

}  // namespace

EdgeIndex::EdgeIndex(std::vector<Segment> segments) : segments_(std::move(segments)) {
  static_assert(tuning::kEdgeIndexLeafSize < (1u << kCountBits));
  if (segments_.empty()) return;
  if (segments_.size() >= (kLeaf >> kCountBits)) throw std::length_error("EdgeIndex: more than 2^27 edges");
  items_.reserve(segments_.size());
  for (uint32_t i = 0; i < segments_.size(); ++i) items_.push_back({segments_[i].a, segments_[i].b, i});
  nodes_.reserve(segments_.size() / tuning::kEdgeIndexLeafSize + 1);
  root_ = build(0, static_cast<uint32_t>(items_.size()), root_box_);
}

// Splits at the median centre along the longer side of the centres' box, down to leaves of
// at most kEdgeIndexLeafSize segments; items_ ends in leaf order. Returns the reference to
// the subtree, and its box.
uint32_t EdgeIndex::build(uint32_t begin, uint32_t end, geometry::BBox& box) {
  if (end - begin <= tuning::kEdgeIndexLeafSize) {
    for (uint32_t k = begin; k < end; ++k) {
      box.add(items_[k].a);
      box.add(items_[k].b);
    }
    return kLeaf | begin << kCountBits | (end - begin);
  }
  geometry::BBox centres;  // of twice the centres: only compared
  for (uint32_t k = begin; k < end; ++k) centres.add(items_[k].a + items_[k].b);
  const bool along_x = centres.xmax - centres.xmin >= centres.ymax - centres.ymin;
  const uint32_t mid = begin + (end - begin) / 2;
  const auto by_centre = [along_x](const Item& i, const Item& j) {
    const double ci = along_x ? i.a.x + i.b.x : i.a.y + i.b.y, cj = along_x ? j.a.x + j.b.x : j.a.y + j.b.y;
    return ci < cj || (ci == cj && i.index < j.index);
  };
  std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end, by_centre);
  const auto node = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({});
  geometry::BBox sub[2];
  const uint32_t left = build(begin, mid, sub[0]), right = build(mid, end, sub[1]);
  Node& n = nodes_[node];
  n.child[0] = left;
  n.child[1] = right;
  for (int c = 0; c < 2; ++c) {
    n.x0[c] = down(sub[c].xmin);
    n.y0[c] = down(sub[c].ymin);
    n.x1[c] = up(sub[c].xmax);
    n.y1[c] = up(sub[c].ymax);
    box.add(sub[c]);
  }
  return node;
}

NearestSegment EdgeIndex::nearest(Point q) const {
  // Squared distance from q to a box: at most that to anything inside it.
  auto box_distance = [&q](double x0, double y0, double x1, double y1) {
    const double dx = q.x < x0 ? x0 - q.x : (q.x > x1 ? q.x - x1 : 0.0);
    const double dy = q.y < y0 ? y0 - q.y : (q.y > y1 ? q.y - y1 : 0.0);
    return dx * dx + dy * dy;
  };
  double best = std::numeric_limits<double>::infinity();
  Point best_point{};
  uint32_t best_index = 0;
  struct Entry {
    uint32_t ref;
    double d;
  };
  Entry stack[128];  // depth is log2(segments / leaf size) + 1: far below this
  int top = 0;
  stack[top++] = {root_, box_distance(root_box_.xmin, root_box_.ymin, root_box_.xmax, root_box_.ymax)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d >= best) continue;
    if (e.ref & kLeaf) {
      const uint32_t first = (e.ref & ~kLeaf) >> kCountBits, count = e.ref & ((1u << kCountBits) - 1);
      for (uint32_t k = first; k < first + count; ++k) {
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
    const Node& n = nodes_[e.ref];
    const double dl = box_distance(n.x0[0], n.y0[0], n.x1[0], n.y1[0]);
    const double dr = box_distance(n.x0[1], n.y0[1], n.x1[1], n.y1[1]);
    // The nearer child goes on top, so it is searched first and shrinks `best` for the other.
    const int near = dl <= dr ? 0 : 1;
    const double dn = near == 0 ? dl : dr, df = near == 0 ? dr : dl;
    if (df < best) stack[top++] = {n.child[1 - near], df};
    if (dn < best) stack[top++] = {n.child[near], dn};
  }
  NearestSegment out;
  out.index = best_index;
  out.point = best_point;
  out.distance = geometry::distance(q, best_point);
  return out;
}

std::vector<size_t> EdgeIndex::intersected(Point a, Point b) const {
  std::vector<size_t> out;
  intersected(a, b, out);
  return out;
}

void EdgeIndex::intersected(Point a, Point b, std::vector<size_t>& out) const {
  out.clear();
  if (empty()) return;
  // As SegmentTree: a degenerate query is a segment a hair long.
  const Point b2 = a == b ? a + Point{1e-9, 0} : b;
  const K::Segment_3 query(lift(a), lift(b2));
  const double x0 = std::min(a.x, b2.x), x1 = std::max(a.x, b2.x);
  const double y0 = std::min(a.y, b2.y), y1 = std::max(a.y, b2.y);
  const Point d = b2 - a;
  auto may_meet = [&](double bx0, double by0, double bx1, double by1) {
    return !(bx0 > x1 || bx1 < x0 || by0 > y1 || by1 < y0) && line_may_meet(a, d, bx0, by0, bx1, by1);
  };
  const auto do_intersect = K().do_intersect_3_object();
  uint32_t stack[128];
  int top = 0;
  if (may_meet(root_box_.xmin, root_box_.ymin, root_box_.xmax, root_box_.ymax)) stack[top++] = root_;
  while (top > 0) {
    const uint32_t ref = stack[--top];
    if (!(ref & kLeaf)) {
      const Node& n = nodes_[ref];
      for (int c = 0; c < 2; ++c)
        if (may_meet(n.x0[c], n.y0[c], n.x1[c], n.y1[c])) stack[top++] = n.child[c];
      continue;
    }
    const uint32_t first = (ref & ~kLeaf) >> kCountBits, count = ref & ((1u << kCountBits) - 1);
    for (uint32_t k = first; k < first + count; ++k) {
      const Item& it = items_[k];
      if (!may_meet(std::min(it.a.x, it.b.x), std::min(it.a.y, it.b.y), std::max(it.a.x, it.b.x),
                    std::max(it.a.y, it.b.y)))
        continue;
      if (do_intersect(query, K::Segment_3(lift(it.a), lift(it.b)))) out.push_back(it.index);
    }
  }
}

}  // namespace kerf::planner
