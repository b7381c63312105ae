// Region boundaries of rings that do not meet, from nesting and orientation (winding_nested.hpp).
#include "geometry/cgal/winding_nested.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <tuple>

namespace kerf::geometry::cgal {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// CGAL's xy order, in which its sweep meets points.
bool xy_less(Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

CGAL::Orientation turn(Point a, Point b, Point c) {
  return CGAL::orientation(Kernel::Point_2(a.x, a.y), Kernel::Point_2(b.x, b.y), Kernel::Point_2(c.x, c.y));
}

// What the sweep needs of a ring.
struct RingFacts {
  size_t leftmost = 0;    // index of its xy-least vertex
  int orientation = 1;    // +1 counter-clockwise, -1 clockwise
  size_t first_edge = 0;  // the edge (i, i + 1) the arrangement creates first
  Point first_end;        // that edge's xy-greater end: the arrangement's order of loops
};

RingFacts facts_of(const Polyline& r) {
  const size_t n = r.size();
  RingFacts f;
  for (size_t i = 1; i < n; ++i)
    if (xy_less(r[i], r[f.leftmost])) f.leftmost = i;
  // The turn at the xy-least vertex is convex, so it gives the orientation exactly (it is not
  // collinear: that would fold back, a contact).
  const size_t l = f.leftmost;
  f.orientation = turn(r[(l + n - 1) % n], r[l], r[(l + 1) % n]) == CGAL::LEFT_TURN ? 1 : -1;
  // The edge with the xy-least greater end; of two edges ending at one vertex v, the lower
  // one just left of v: the one from u where (u, v, w) turns left, w the other's start.
  bool found = false;
  for (size_t i = 0; i < n; ++i) {
    const Point a = r[i], b = r[(i + 1) % n];
    const Point end = xy_less(a, b) ? b : a;
    if (found && xy_less(f.first_end, end)) continue;
    if (found && end == f.first_end) {
      const Point u = a == end ? b : a;
      const Point w = r[f.first_edge] == end ? r[(f.first_edge + 1) % n] : r[f.first_edge];
      if (turn(u, end, w) != CGAL::LEFT_TURN) continue;
    }
    f.first_edge = i;
    f.first_end = end;
    found = true;
  }
  return f;
}

// A non-vertical edge in the sweep, left end first.
struct SweepEdge {
  Point l, r;
  size_t ring;
  bool rightward;  // the ring runs from l to r: its left side is above
};

// Edges crossing the sweep line, bottom to top. Every two of them overlap in x and do not
// meet, so one end's side of the other edge orders them; points are compared with the edges
// just left of them.
struct Below {
  using is_transparent = void;
  const std::vector<SweepEdge>* edges;
  bool operator()(size_t i, size_t j) const {
    const SweepEdge& e = (*edges)[i];
    const SweepEdge& f = (*edges)[j];
    if (i == j) return false;
    if (e.l.x <= f.l.x) {
      CGAL::Orientation o = turn(e.l, e.r, f.l);
      if (o == CGAL::COLLINEAR) o = turn(e.l, e.r, f.r);  // they share their left end
      return o == CGAL::LEFT_TURN;
    }
    CGAL::Orientation o = turn(f.l, f.r, e.l);
    if (o == CGAL::COLLINEAR) o = turn(f.l, f.r, e.r);
    return o == CGAL::RIGHT_TURN;
  }
  bool operator()(size_t i, Point p) const { return turn((*edges)[i].l, (*edges)[i].r, p) == CGAL::LEFT_TURN; }
  bool operator()(Point p, size_t i) const { return turn((*edges)[i].l, (*edges)[i].r, p) == CGAL::RIGHT_TURN; }
};

// The winding number just outside each ring, next to its leftmost vertex p: the winding just
// above the edge right below p (left of p: ring edges ending at p.x count, starting there do
// not), or 0 with none. That edge's ring starts further left, so its own winding is known.
std::vector<int> windings_outside(const std::vector<Polyline>& rings, const std::vector<RingFacts>& facts) {
  std::vector<int> out(rings.size(), 0);
  if (rings.size() < 2) return out;
  std::vector<SweepEdge> edges;
  for (size_t k = 0; k < rings.size(); ++k) {
    const Polyline& r = rings[k];
    for (size_t i = 0; i < r.size(); ++i) {
      const Point a = r[i], b = r[(i + 1) % r.size()];
      if (a.x != b.x) edges.push_back(a.x < b.x ? SweepEdge{a, b, k, true} : SweepEdge{b, a, k, false});
    }
  }
  enum Kind { Query, Remove, Insert };  // the order at one x
  std::vector<std::tuple<double, Kind, size_t>> events;
  events.reserve(2 * edges.size() + rings.size());
  for (size_t k = 0; k < rings.size(); ++k) events.emplace_back(rings[k][facts[k].leftmost].x, Query, k);
  for (size_t i = 0; i < edges.size(); ++i) {
    events.emplace_back(edges[i].l.x, Insert, i);
    events.emplace_back(edges[i].r.x, Remove, i);
  }
  std::sort(events.begin(), events.end());
  std::set<size_t, Below> line(Below{&edges});
  std::vector<std::set<size_t, Below>::iterator> where(edges.size());
  for (const auto& [x, kind, id] : events) {
    if (kind == Insert) {
      where[id] = line.insert(id).first;
    } else if (kind == Remove) {
      line.erase(where[id]);
    } else {
      const Point p = rings[id][facts[id].leftmost];
      auto above = line.lower_bound(p);
      if (above == line.begin()) continue;
      const SweepEdge& e = edges[*std::prev(above)];
      // The ring's left side has the greater winding, by one.
      const int on_left = out[e.ring] + (facts[e.ring].orientation > 0 ? 1 : 0);
      out[id] = e.rightward ? on_left : on_left - 1;
    }
  }
  return out;
}

}  // namespace

std::vector<WindingLoop> nested_winding_boundary(const std::vector<Polyline>& rings, WindingRule rule) {
  std::vector<RingFacts> facts;
  facts.reserve(rings.size());
  for (const Polyline& r : rings) facts.push_back(facts_of(r));
  const std::vector<int> outside = windings_outside(rings, facts);
  std::vector<size_t> order(rings.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return xy_less(facts[a].first_end, facts[b].first_end); });
  std::vector<WindingLoop> out;
  for (size_t k : order) {
    const bool in = inside_by(rule, outside[k] + facts[k].orientation);
    if (in == inside_by(rule, outside[k])) continue;  // the same on both sides: no boundary
    const Polyline& r = rings[k];
    const size_t n = r.size();
    const size_t e = facts[k].first_edge;
    WindingLoop loop;
    loop.source = static_cast<int>(k);
    loop.points.reserve(n);
    // The region on the left: counter-clockwise round its inside, clockwise round a hole.
    if (in == (facts[k].orientation > 0)) {
      for (size_t i = 0; i < n; ++i) loop.points.push_back(r[(e + i) % n]);
    } else {
      for (size_t i = 0; i < n; ++i) loop.points.push_back(r[(e + 1 + n - i) % n]);
    }
    out.push_back(std::move(loop));
  }
  return out;
}

}  // namespace kerf::geometry::cgal
