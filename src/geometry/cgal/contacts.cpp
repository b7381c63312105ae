#include "geometry/cgal/contacts.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <map>
#include <utility>

namespace kerf::geometry::cgal {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;

struct EdgeId {
  size_t ring;
  size_t index;  // edge from vertex index to index + 1 (mod the ring's size)
};
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, EdgeId>;

CgalPoint at(const Polyline& ring, size_t i) {
  const Point p = ring[i % ring.size()];
  return {p.x, p.y};
}

// Two consecutive edges a -> v -> b meet only at v unless they fold back onto each other.
// Orientation rather than collinear (the same exact answer, and the kernel filters it
// statically first); for collinear points, v lies between a and b when its coordinates do: plain
// comparisons of doubles, exact, as CGAL::collinear_are_ordered_along_line compares them.
bool between_on_line(const CgalPoint& a, const CgalPoint& v, const CgalPoint& b) {
  if (a.x() < v.x()) return !(b.x() < v.x());
  if (v.x() < a.x()) return !(v.x() < b.x());
  if (a.y() < v.y()) return !(b.y() < v.y());
  if (v.y() < a.y()) return !(v.y() < b.y());
  return true;  // a == v
}

bool folds_back(const CgalPoint& a, const CgalPoint& v, const CgalPoint& b) {
  return CGAL::orientation(a, v, b) == CGAL::COLLINEAR && !between_on_line(a, v, b);
}

// Where two edges that are known to meet do so (approximately: for messages only).
Point meeting_point(const Kernel::Segment_2& s, const Kernel::Segment_2& t) {
  for (const CgalPoint& p : {s.source(), s.target()})
    if (t.has_on(p)) return {p.x(), p.y()};
  for (const CgalPoint& p : {t.source(), t.target()})
    if (s.has_on(p)) return {p.x(), p.y()};
  const auto x = CGAL::intersection(s, t);
  if (x)
    if (const CgalPoint* p = boost::get<CgalPoint>(&*x)) return {p->x(), p->y()};
  return {s.source().x(), s.source().y()};
}

// The first pass boxes runs of this many consecutive edges: a sixteenth of the boxes for CGAL's
// box intersection (most of find_contacts' time on a drawing whose loops do not meet), for a
// few cheap box tests per edge against its own run and its neighbours. 8, 16 and 32 read the
// 10^6-vertex bench SVGs within 10 % of each other, 4 is 25 % slower; larger runs test more
// edges where runs pass close by. The answer does not depend on it, only the time
// (tests/geometry/contacts_test.cpp compares it with every pair of edges for runs of 1 to 64).
constexpr size_t kContactRun = 16;

struct RunId {
  size_t ring;
  size_t first;  // edges first .. first + count - 1
  size_t count;
};
using RunBox = CGAL::Box_intersection_d::Box_with_info_d<double, 2, RunId>;

struct EdgeBox {
  double xmin, ymin, xmax, ymax;
};

bool overlap(const EdgeBox& e, const EdgeBox& f) {
  return e.xmin <= f.xmax && f.xmin <= e.xmax && e.ymin <= f.ymax && f.ymin <= e.ymax;
}

// The edges of one run (those whose boxes reach into `within`, when given), by index in the
// ring, with their boxes.
struct RunEdges {
  std::vector<size_t> index;
  std::vector<EdgeBox> box;

  void load(const Polyline& ring, const RunId& run, const EdgeBox* within) {
    index.clear();
    box.clear();
    const size_t n = ring.size();
    for (size_t i = run.first; i < run.first + run.count; ++i) {
      const Point a = ring[i], b = ring[i + 1 == n ? 0 : i + 1];
      const EdgeBox e{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
      if (within && !overlap(e, *within)) continue;
      index.push_back(i);
      box.push_back(e);
    }
  }
};

// Thrown out of the box intersection at the first contact: the full pass takes over.
struct Met {};

// Edge k of run edges `e` (ring r) and edge l of `f` (ring s) meet, not being consecutive
// edges of one ring: find_contacts' test, after their boxes.
bool edges_meet(const std::vector<Polyline>& rings, size_t r, const RunEdges& e, size_t k, size_t s,
                const RunEdges& f, size_t l) {
  if (!overlap(e.box[k], f.box[l])) return false;
  const size_t i = e.index[k], j = f.index[l];
  if (r == s) {
    const size_t n = rings[r].size();
    if (i == j || (i + 1) % n == j || (j + 1) % n == i) return false;
  }
  return CGAL::do_intersect(Kernel::Segment_2(at(rings[r], i), at(rings[r], i + 1)),
                            Kernel::Segment_2(at(rings[s], j), at(rings[s], j + 1)));
}

EdgeBox box_of(const RunBox& b) { return {b.min_coord(0), b.min_coord(1), b.max_coord(0), b.max_coord(1)}; }

// The ring's runs, boxed; true if two edges of one run meet or the ring folds back.
bool box_runs(const std::vector<Polyline>& rings, size_t r, size_t run, RunEdges& edges,
              std::vector<RunBox>& boxes) {
  const Polyline& ring = rings[r];
  const size_t n = ring.size();
  for (size_t i = 0; n > 3 && i < n; ++i)
    if (folds_back(at(ring, i), at(ring, i + 1), at(ring, i + 2))) return true;
  for (size_t first = 0; first < n; first += run) {
    const RunId id{r, first, std::min(run, n - first)};
    edges.load(ring, id, nullptr);
    EdgeBox b = edges.box.front();
    for (const EdgeBox& e : edges.box) b = {std::min(b.xmin, e.xmin), std::min(b.ymin, e.ymin),
                                            std::max(b.xmax, e.xmax), std::max(b.ymax, e.ymax)};
    boxes.emplace_back(CGAL::Bbox_2(b.xmin, b.ymin, b.xmax, b.ymax), id);
    for (size_t k = 0; k < id.count; ++k)
      for (size_t l = k + 2; l < id.count; ++l)
        if (edges_meet(rings, r, edges, k, r, edges, l)) return true;
  }
  return false;
}

}  // namespace

// Runs of `run` edges are boxed; the edges of two runs whose boxes overlap, and of one run,
// are tested pairwise after their own boxes.
bool any_contact(const std::vector<Polyline>& rings, size_t run) {
  std::vector<RunBox> boxes;
  RunEdges in_a, in_b;
  for (size_t r = 0; r < rings.size(); ++r)
    if (box_runs(rings, r, run, in_a, boxes)) return true;
  auto report = [&](const RunBox& x, const RunBox& y) {
    const EdgeBox bx = box_of(x), by = box_of(y);
    in_a.load(rings[x.info().ring], x.info(), &by);
    if (in_a.index.empty()) return;
    in_b.load(rings[y.info().ring], y.info(), &bx);
    for (size_t k = 0; k < in_a.index.size(); ++k)
      for (size_t l = 0; l < in_b.index.size(); ++l)
        if (edges_meet(rings, x.info().ring, in_a, k, y.info().ring, in_b, l)) throw Met{};
  };
  try {
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), report);
  } catch (const Met&) {
    return true;
  }
  return false;
}

bool Contacts::none() const {
  return pairs.empty() && !flat_triangle && std::find(self.begin(), self.end(), true) == self.end();
}

Contacts find_contacts(const std::vector<Polyline>& rings) {
  Contacts out;
  out.self.assign(rings.size(), false);
  out.self_at.assign(rings.size(), Point{});
  for (const Polyline& r : rings)
    if (r.size() == 3 && CGAL::collinear(at(r, 0), at(r, 1), at(r, 2))) out.flat_triangle = true;
  // Most drawings' loops do not meet: a cheaper pass says so, and finds nothing else.
  if (!any_contact(rings, kContactRun)) return out;
  std::vector<Box> boxes;
  size_t edges = 0;
  for (const Polyline& r : rings) edges += r.size();
  boxes.reserve(edges);
  for (size_t r = 0; r < rings.size(); ++r) {
    const size_t n = rings[r].size();
    for (size_t i = 0; i < n; ++i) {
      const CgalPoint a = at(rings[r], i), b = at(rings[r], i + 1);
      boxes.emplace_back(a.bbox() + b.bbox(), EdgeId{r, i});
    }
  }
  std::map<std::pair<size_t, size_t>, Point> pairs;
  auto report = [&](const Box& x, const Box& y) {
    const EdgeId e = x.info(), f = y.info();
    const Polyline& re = rings[e.ring];
    const Polyline& rf = rings[f.ring];
    const Kernel::Segment_2 s(at(re, e.index), at(re, e.index + 1));
    const Kernel::Segment_2 t(at(rf, f.index), at(rf, f.index + 1));
    if (e.ring == f.ring) {
      const size_t n = re.size();
      if (out.self[e.ring]) return;
      const bool next = (e.index + 1) % n == f.index, prev = (f.index + 1) % n == e.index;
      if (next || prev) {
        // Consecutive edges: a contact only if they fold back (a spike).
        const size_t first = next ? e.index : f.index;
        if (n > 3 && folds_back(at(re, first), at(re, first + 1), at(re, first + 2))) {
          out.self[e.ring] = true;
          out.self_at[e.ring] = {at(re, first + 1).x(), at(re, first + 1).y()};
        }
        return;
      }
      if (!CGAL::do_intersect(s, t)) return;
      out.self[e.ring] = true;
      out.self_at[e.ring] = meeting_point(s, t);
      return;
    }
    const auto key = std::minmax(e.ring, f.ring);
    if (pairs.count(key) || !CGAL::do_intersect(s, t)) return;
    pairs.emplace(key, meeting_point(s, t));
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), report);
  for (const auto& [key, p] : pairs) out.pairs.push_back({key.first, key.second, p});
  return out;
}

}  // namespace kerf::geometry::cgal
