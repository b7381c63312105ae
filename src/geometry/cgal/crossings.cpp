#include "geometry/cgal/crossings.hpp"

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_sweep_2_algorithms.h>
#include <CGAL/box_intersection_d.h>

#include <list>

namespace kerf::geometry::cgal {
namespace {
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<Kernel>;
using CgalPoint = Kernel::Point_2;
using CgalSegment = Traits::Curve_2;

// The broad phase: exact predicates on the input doubles, no exact constructions.
using Filter = CGAL::Exact_predicates_inexact_constructions_kernel;
using FilterPoint = Filter::Point_2;

struct Edge {
  Point a, b;
  size_t owner;
};
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, size_t>;

FilterPoint fp(Point p) { return {p.x, p.y}; }

// Two edges that share an endpoint v and meet nowhere else: the sweep does not report v for
// them (an endpoint of both is no intersection), so they need not go to it. They meet beyond
// v only if they fold back onto each other (collinear, the far ends on the same side of v).
bool meet_only_at_shared_end(const Edge& e, const Edge& f) {
  Point v, x, y;
  if (e.a == f.a) v = e.a, x = e.b, y = f.b;
  else if (e.a == f.b) v = e.a, x = e.b, y = f.a;
  else if (e.b == f.a) v = e.b, x = e.a, y = f.b;
  else if (e.b == f.b) v = e.b, x = e.a, y = f.a;
  else return false;
  return !CGAL::collinear(fp(x), fp(v), fp(y)) || CGAL::collinear_are_ordered_along_line(fp(x), fp(v), fp(y));
}

// Which edges meet another edge other than at a shared endpoint: candidate pairs from CGAL's
// box intersection (closed boxes, so touching counts), then an exact do_intersect. Every
// point the sweep would report lies on two such edges, and an edge through it meets both.
std::vector<bool> edges_that_meet(const std::vector<Edge>& edges) {
  std::vector<Box> boxes;
  boxes.reserve(edges.size());
  for (size_t i = 0; i < edges.size(); ++i)
    boxes.emplace_back(fp(edges[i].a).bbox() + fp(edges[i].b).bbox(), i);
  std::vector<bool> meets(edges.size(), false);
  auto report = [&](const Box& x, const Box& y) {
    const Edge& e = edges[x.info()];
    const Edge& f = edges[y.info()];
    if (meet_only_at_shared_end(e, f)) return;
    if (!CGAL::do_intersect(Filter::Segment_2(fp(e.a), fp(e.b)), Filter::Segment_2(fp(f.a), fp(f.b)))) return;
    meets[x.info()] = meets[y.info()] = true;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), report);
  return meets;
}

}  // namespace

std::optional<Crossing> find_crossing(const std::vector<const Polyline*>& loops) {
  std::vector<Edge> edges;
  for (size_t l = 0; l < loops.size(); ++l) {
    const Polyline& ring = *loops[l];
    const size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
      const Point a = ring[i], b = ring[(i + 1) % n];
      if (a == b) continue;  // callers remove these; never hand CGAL a degenerate segment
      edges.push_back({a, b, l});
    }
  }
  // The exact sweep sees only the edges that meet another one: the same intersection points,
  // in the same order, and the same owners, as the sweep over every edge; usually none.
  const std::vector<bool> meets = edges_that_meet(edges);
  std::vector<CgalSegment> segments;
  for (size_t i = 0; i < edges.size(); ++i)
    if (meets[i]) segments.emplace_back(CgalPoint(edges[i].a.x, edges[i].a.y), CgalPoint(edges[i].b.x, edges[i].b.y));
  if (segments.empty()) return std::nullopt;
  std::list<CgalPoint> points;
  CGAL::compute_intersection_points(segments.begin(), segments.end(), std::back_inserter(points),
                                    /*report_endpoints=*/false);
  if (points.empty()) return std::nullopt;
  const CgalPoint& p = points.front();
  Crossing c;
  c.at = {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
  // The owners from every edge in input order, as the sweep over every edge had them (an
  // edge that only ends at p was not swept); the box keeps most edges from the exact test.
  const CGAL::Bbox_2 near = p.bbox();
  bool found_first = false;
  for (const Edge& e : edges) {
    if (!CGAL::do_overlap(fp(e.a).bbox() + fp(e.b).bbox(), near)) continue;
    if (!Kernel::Segment_2(CgalPoint(e.a.x, e.a.y), CgalPoint(e.b.x, e.b.y)).has_on(p)) continue;
    if (!found_first) {
      c.loop_a = c.loop_b = e.owner;
      found_first = true;
    } else if (e.owner != c.loop_a) {
      c.loop_b = e.owner;
      break;
    }
  }
  return c;
}

}  // namespace kerf::geometry::cgal
