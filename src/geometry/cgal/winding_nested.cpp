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
    const Point a = r[i], b = r[i + 1 == n ? 0 : i + 1];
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

// A non-vertical edge, left end first.
struct Edge {
  Point l, r;
};

// Of two edges that overlap in x and do not meet, whether e is below f: one end's side of the
// other edge orders them (the other end's where they share their left end).
bool below(const Edge& e, const Edge& f) {
  if (e.l.x <= f.l.x) {
    CGAL::Orientation o = turn(e.l, e.r, f.l);
    if (o == CGAL::COLLINEAR) o = turn(e.l, e.r, f.r);  // they share their left end
    return o == CGAL::LEFT_TURN;
  }
  CGAL::Orientation o = turn(f.l, f.r, e.l);
  if (o == CGAL::COLLINEAR) o = turn(f.l, f.r, e.r);
  return o == CGAL::RIGHT_TURN;
}

// A maximal run of a ring's edges that all go right (or all left), vertical ones among them:
// x-monotone, so at most one of its non-vertical edges spans any x. The sweep holds these
// rather than edges: a ring has far fewer of them (10^6 edges of 600 rings, about 1200).
struct Chain {
  const Polyline* ring = nullptr;
  size_t ring_index = 0;
  size_t first = 0;  // ring vertex where the run starts, in ring order
  size_t count = 0;  // edges
  bool rightward = true;  // the ring runs left to right along it: its left side is above

  // The k-th vertex from the left.
  Point vertex(size_t k) const {
    const size_t n = ring->size();
    return (*ring)[(first + (rightward ? k : count - k)) % n];
  }
  double lo() const { return vertex(0).x; }
  double hi() const { return vertex(count).x; }

  // The edge over x: with `at_end`, the one with l.x < x <= r.x (lo < x <= hi), else the one
  // with l.x <= x < r.x (lo <= x < hi).
  Edge edge_at(double x, bool at_end) const {
    size_t lo_k = 1, hi_k = count;  // the first vertex k past x lies in [lo_k, hi_k]
    while (lo_k < hi_k) {
      const size_t mid = lo_k + (hi_k - lo_k) / 2;
      const double vx = vertex(mid).x;
      if (at_end ? vx >= x : vx > x) hi_k = mid;
      else lo_k = mid + 1;
    }
    return {vertex(lo_k - 1), vertex(lo_k)};
  }
};

// The ring's chains, from its xy-least vertex: the edges before it come from the right and
// those after it leave to the right, so no chain wraps round it.
void add_chains(const Polyline& r, size_t index, size_t leftmost, std::vector<Chain>& out) {
  const size_t n = r.size();
  int dir = 0;  // of the chain being grown: +1 right, -1 left, 0 none yet
  size_t start = 0;  // its first edge, counted from the leftmost vertex
  for (size_t k = 0; k <= n; ++k) {
    int d = 0;
    if (k < n) {
      const Point a = r[(leftmost + k) % n], b = r[(leftmost + k + 1) % n];
      d = a.x < b.x ? 1 : a.x > b.x ? -1 : 0;
    }
    if (k < n && (d == 0 || dir == 0 || d == dir)) {
      if (d != 0) dir = d;
      continue;
    }
    if (dir != 0) out.push_back({&r, index, (leftmost + start) % n, k - start, dir > 0});
    start = k;
    dir = d;
  }
}

// Chains crossing the sweep line, bottom to top, compared by their edges at the line's x (just
// right of it): chains do not cross, so the order holds while both are in. Points are
// compared with the edges just left of them.
struct Below {
  using is_transparent = void;
  const std::vector<Chain>* chains;
  const double* x;  // where the sweep inserts
  bool operator()(size_t i, size_t j) const {
    if (i == j) return false;
    return below((*chains)[i].edge_at(*x, false), (*chains)[j].edge_at(*x, false));
  }
  bool operator()(size_t i, Point p) const {
    const Edge e = (*chains)[i].edge_at(p.x, true);
    return turn(e.l, e.r, p) == CGAL::LEFT_TURN;
  }
  bool operator()(Point p, size_t i) const {
    const Edge e = (*chains)[i].edge_at(p.x, true);
    return turn(e.l, e.r, p) == CGAL::RIGHT_TURN;
  }
};

// The winding number just outside each ring, next to its leftmost vertex p: the winding just
// above the edge right below p (left of p: ring edges ending at p.x count, starting there do
// not), or 0 with none. That edge's ring starts further left, so its own winding is known.
std::vector<int> windings_outside(const std::vector<Polyline>& rings, const std::vector<RingFacts>& facts) {
  std::vector<int> out(rings.size(), 0);
  if (rings.size() < 2) return out;
  std::vector<Chain> chains;
  for (size_t k = 0; k < rings.size(); ++k) add_chains(rings[k], k, facts[k].leftmost, chains);
  enum Kind { Query, Remove, Insert };  // the order at one x
  std::vector<std::tuple<double, Kind, size_t>> events;
  events.reserve(2 * chains.size() + rings.size());
  for (size_t k = 0; k < rings.size(); ++k) events.emplace_back(rings[k][facts[k].leftmost].x, Query, k);
  for (size_t i = 0; i < chains.size(); ++i) {
    events.emplace_back(chains[i].lo(), Insert, i);
    events.emplace_back(chains[i].hi(), Remove, i);
  }
  std::sort(events.begin(), events.end());
  double sweep_x = 0;
  std::set<size_t, Below> line(Below{&chains, &sweep_x});
  std::vector<std::set<size_t, Below>::iterator> where(chains.size());
  for (const auto& [x, kind, id] : events) {
    if (kind == Insert) {
      sweep_x = x;
      where[id] = line.insert(id).first;
    } else if (kind == Remove) {
      line.erase(where[id]);
    } else {
      const Point p = rings[id][facts[id].leftmost];
      auto above = line.lower_bound(p);
      if (above == line.begin()) continue;
      const Chain& c = chains[*std::prev(above)];
      // The ring's left side has the greater winding, by one.
      const int on_left = out[c.ring_index] + (facts[c.ring_index].orientation > 0 ? 1 : 0);
      out[id] = c.rightward ? on_left : on_left - 1;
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
    if (in == (facts[k].orientation > 0)) {  // r[e], r[e + 1], ..., r[e - 1]
      loop.points.insert(loop.points.end(), r.begin() + static_cast<std::ptrdiff_t>(e), r.end());
      loop.points.insert(loop.points.end(), r.begin(), r.begin() + static_cast<std::ptrdiff_t>(e));
    } else {  // r[e + 1], r[e], ..., r[e + 2]
      const size_t from = e + 1 == n ? 0 : e + 1;
      loop.points.insert(loop.points.end(), r.rend() - static_cast<std::ptrdiff_t>(from) - 1, r.rend());
      loop.points.insert(loop.points.end(), r.rbegin(), r.rend() - static_cast<std::ptrdiff_t>(from) - 1);
    }
    out.push_back(std::move(loop));
  }
  return out;
}

}  // namespace kerf::geometry::cgal
