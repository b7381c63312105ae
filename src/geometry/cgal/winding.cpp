// Region boundaries by winding number over an exact CGAL arrangement (winding.hpp).
#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <deque>
#include <limits>
#include <unordered_set>

#include "geometry/cgal/overlaps.hpp"
#include "geometry/cgal/winding.hpp"
#include "geometry/cgal/winding_nested.hpp"

namespace kerf::geometry::cgal {
namespace {

// What an arrangement edge remembers of the ring edges lying on it.
struct EdgeData {
  int delta = 0;  // +1 per ring edge running left to right (xy order), -1 per edge running back
  int ring = -1;  // the ring they all come from; -2 when several
};
struct MergeData {
  EdgeData operator()(const EdgeData& a, const EdgeData& b) const {
    return {a.delta + b.delta, a.ring == b.ring ? a.ring : -2};
  }
};

// Rings that may cross: an exact arrangement, crossing points constructed exactly.
struct Crossing {
  using Base = CGAL::Arr_segment_traits_2<CGAL::Exact_predicates_exact_constructions_kernel>;
  using Traits = CGAL::Arr_curve_data_traits_2<Base, EdgeData, MergeData>;
  using BaseInput = Base::Curve_2;
  using Input = Traits::Curve_2;
  template <class Arr, class It>
  static void insert(Arr& arr, It first, It last) { CGAL::insert(arr, first, last); }
};
constexpr int kUnset = std::numeric_limits<int>::min();

// Winding numbers by a walk over faces from the unbounded one (winding 0). Crossing an edge
// from its left face to its right face lowers the winding by the edges' signed count.
template <class Arrangement>
void set_windings(Arrangement& arr) {
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) f->set_data(kUnset);
  std::deque<typename Arrangement::Face_handle> todo;
  arr.unbounded_face()->set_data(0);
  todo.push_back(arr.unbounded_face());
  auto visit_ccb = [&](typename Arrangement::Halfedge_handle first, int w) {
    auto h = first;
    do {
      const EdgeData& d = h->curve().data();
      const int s = h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? d.delta : -d.delta;
      auto g = h->twin()->face();
      if (g->data() == kUnset) {
        g->set_data(w - s);
        todo.push_back(g);
      }
      h = h->next();
    } while (h != first);
  };
  while (!todo.empty()) {
    auto f = todo.front();
    todo.pop_front();
    const int w = f->data();
    for (auto c = f->outer_ccbs_begin(); c != f->outer_ccbs_end(); ++c) visit_ccb(*c, w);
    for (auto c = f->inner_ccbs_begin(); c != f->inner_ccbs_end(); ++c) visit_ccb(*c, w);
  }
}

template <class Kind>
std::vector<WindingLoop> boundary(const std::vector<Polyline>& rings, WindingRule rule) {
  using Point2 = typename Kind::Base::Point_2;
  using Arrangement = CGAL::Arrangement_2<typename Kind::Traits, CGAL::Arr_face_extended_dcel<typename Kind::Traits, int>>;
  std::vector<LineEdge> edges;
  for (size_t r = 0; r < rings.size(); ++r) {
    const Polyline& ring = rings[r];
    for (size_t i = 0; i < ring.size(); ++i) {
      const Point a = ring[i], b = ring[(i + 1) % ring.size()];
      if (a == b) continue;
      const bool rightward = a.x < b.x || (a.x == b.x && a.y < b.y);
      edges.push_back({rightward ? a : b, rightward ? b : a, rightward ? 1 : -1, static_cast<int>(r)});
    }
  }
  // Overlaps merged before the sweep, which merges them at a cost cubic in their number (overlaps.hpp).
  std::vector<typename Kind::Input> curves;
  // Each segment as its ring runs (delta -1: from b to a): to_double of a crossing point gives
  // the lazy kernel's approximation, which depends on the operands' order.
  for (const LineEdge& e : merge_overlaps(edges)) {
    const Point from = e.delta < 0 ? e.b : e.a, to = e.delta < 0 ? e.a : e.b;
    curves.emplace_back(typename Kind::BaseInput(Point2(from.x, from.y), Point2(to.x, to.y)), EdgeData{e.delta, e.ring});
  }
  Arrangement arr;
  Kind::insert(arr, curves.begin(), curves.end());
  set_windings(arr);

  using Halfedge = typename Arrangement::Halfedge_handle;
  auto inside = [rule](typename Arrangement::Face_handle f) { return inside_by(rule, f->data()); };
  auto on_boundary = [&](Halfedge h) { return inside(h->face()) && !inside(h->twin()->face()); };
  std::vector<WindingLoop> out;
  std::unordered_set<const void*> done;
  done.reserve(arr.number_of_halfedges());
  for (auto e = arr.halfedges_begin(); e != arr.halfedges_end(); ++e) {
    Halfedge h = e;
    if (!on_boundary(h) || done.count(&*h)) continue;
    WindingLoop loop;
    int source = h->curve().data().ring;
    auto cur = h;
    do {
      done.insert(&*cur);
      const auto& p = cur->source()->point();
      loop.points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
      if (cur->curve().data().ring != source) source = -2;
      // Next boundary edge out of cur's target: turn through the inside faces around it.
      auto next = cur->next();
      while (!on_boundary(next)) next = next->twin()->next();
      cur = next;
    } while (cur != h);
    loop.source = source < 0 ? -1 : source;
    out.push_back(std::move(loop));
  }
  return out;
}

}  // namespace

bool inside_by(WindingRule rule, int w) {
  switch (rule) {
    case WindingRule::Positive: return w >= 1;
    case WindingRule::NonZero: return w != 0;
    case WindingRule::EvenOdd: return w % 2 != 0;
  }
  return false;
}

std::vector<WindingLoop> positive_winding_boundary(const std::vector<Polyline>& rings) {
  return winding_boundary(rings, WindingRule::Positive);
}

std::vector<WindingLoop> winding_boundary(const std::vector<Polyline>& rings, WindingRule rule, RingContacts contacts) {
  return contacts == RingContacts::None ? nested_winding_boundary(rings, rule) : boundary<Crossing>(rings, rule);
}

}  // namespace kerf::geometry::cgal
