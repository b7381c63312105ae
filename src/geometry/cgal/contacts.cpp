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
bool folds_back(const CgalPoint& a, const CgalPoint& v, const CgalPoint& b) {
  return CGAL::collinear(a, v, b) && !CGAL::collinear_are_ordered_along_line(a, v, b);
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

// The first pass boxes runs of this many consecutive edges: an eighth of the boxes for CGAL's
// box intersection (most of find_contacts' time on a drawing whose loops do not meet), for 2K
// cheap box tests per edge against its neighbour runs. The answer does not depend on it, only
// the time (tests/geometry/contacts_test.cpp compares both passes on every run length).
constexpr size_t kContactRun = 8;

struct RunId {
  size_t ring;
  size_t first;  // edges first .. first + count - 1
  size_t count;
};
using RunBox = CGAL::Box_intersection_d::Box_with_info_d<double, 2, RunId>;

struct EdgeBox {
  double xmin, ymin, xmax, ymax;
};

EdgeBox edge_box(const Polyline& ring, size_t i) {
  const Point a = ring[i % ring.size()], b = ring[(i + 1) % ring.size()];
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

bool overlap(const EdgeBox& e, const EdgeBox& f) {
  return e.xmin <= f.xmax && f.xmin <= e.xmax && e.ymin <= f.ymax && f.ymin <= e.ymax;
}

// Thrown out of the box intersection at the first contact: the full pass takes over.
struct Met {};

// Edges i of ring r and j of ring s (not consecutive in one ring) meet: find_contacts' test.
bool edges_meet(const std::vector<Polyline>& rings, size_t r, size_t i, size_t s, size_t j) {
  if (r == s) {
    const size_t n = rings[r].size();
    if (i == j || (i + 1) % n == j || (j + 1) % n == i) return false;
  }
  if (!overlap(edge_box(rings[r], i), edge_box(rings[s], j))) return false;
  return CGAL::do_intersect(Kernel::Segment_2(at(rings[r], i), at(rings[r], i + 1)),
                            Kernel::Segment_2(at(rings[s], j), at(rings[s], j + 1)));
}

// The edges of run `a` whose boxes reach into `box`.
void edges_into(const std::vector<Polyline>& rings, const RunId& a, const EdgeBox& box,
                std::vector<size_t>& out) {
  out.clear();
  for (size_t i = a.first; i < a.first + a.count; ++i)
    if (overlap(edge_box(rings[a.ring], i), box)) out.push_back(i);
}

EdgeBox box_of(const RunBox& b) { return {b.min_coord(0), b.min_coord(1), b.max_coord(0), b.max_coord(1)}; }

}  // namespace

// Runs of `run` edges are boxed; the edges of two runs whose boxes overlap, and of one run,
// are tested pairwise after their own boxes.
bool any_contact(const std::vector<Polyline>& rings, size_t run) {
  std::vector<RunBox> boxes;
  for (size_t r = 0; r < rings.size(); ++r) {
    const Polyline& ring = rings[r];
    const size_t n = ring.size();
    for (size_t i = 0; n > 3 && i < n; ++i)
      if (folds_back(at(ring, i), at(ring, i + 1), at(ring, i + 2))) return true;
    for (size_t first = 0; first < n; first += run) {
      const RunId id{r, first, std::min(run, n - first)};
      CGAL::Bbox_2 box = at(ring, first).bbox();
      for (size_t i = first + 1; i <= first + id.count; ++i) box += at(ring, i).bbox();
      boxes.emplace_back(box, id);
      for (size_t i = first; i < first + id.count; ++i)
        for (size_t j = i + 2; j < first + id.count; ++j)
          if (edges_meet(rings, r, i, r, j)) return true;
    }
  }
  std::vector<size_t> in_a, in_b;
  auto report = [&](const RunBox& x, const RunBox& y) {
    edges_into(rings, x.info(), box_of(y), in_a);
    if (in_a.empty()) return;
    edges_into(rings, y.info(), box_of(x), in_b);
    for (size_t i : in_a)
      for (size_t j : in_b)
        if (edges_meet(rings, x.info().ring, i, y.info().ring, j)) throw Met{};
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
