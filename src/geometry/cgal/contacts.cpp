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

}  // namespace

bool Contacts::none() const {
  return pairs.empty() && !flat_triangle && std::find(self.begin(), self.end(), true) == self.end();
}

Contacts find_contacts(const std::vector<Polyline>& rings) {
  Contacts out;
  out.self.assign(rings.size(), false);
  out.self_at.assign(rings.size(), Point{});
  std::vector<Box> boxes;
  size_t edges = 0;
  for (const Polyline& r : rings) edges += r.size();
  boxes.reserve(edges);
  for (size_t r = 0; r < rings.size(); ++r) {
    const size_t n = rings[r].size();
    if (n == 3 && CGAL::collinear(at(rings[r], 0), at(rings[r], 1), at(rings[r], 2))) out.flat_triangle = true;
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
