#include "geometry/cgal/overlaps.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace kerf::geometry::cgal {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, size_t>;

bool before(Point p, Point q) { return p.x < q.x || (p.x == q.x && p.y < q.y); }

Kernel::Point_2 at(Point p) { return {p.x, p.y}; }

// Collinear, and the stretch both cover is more than a point.
bool overlapping(const LineEdge& e, const LineEdge& f) {
  if (CGAL::orientation(at(e.a), at(e.b), at(f.a)) != CGAL::COLLINEAR ||
      CGAL::orientation(at(e.a), at(e.b), at(f.b)) != CGAL::COLLINEAR)
    return false;
  const Point from = before(e.a, f.a) ? f.a : e.a;
  const Point to = before(e.b, f.b) ? e.b : f.b;
  return before(from, to);
}

class Sets {
 public:
  explicit Sets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), size_t{0}); }
  size_t find(size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  // The set keeps its smallest index as its root: that edge is where the pieces go.
  void unite(size_t i, size_t j) {
    i = find(i), j = find(j);
    if (i != j) parent_[std::max(i, j)] = std::min(i, j);
  }

 private:
  std::vector<size_t> parent_;
};

// Sets of overlapping edges, by union over the pairs CGAL's box intersection proposes. Its
// cost is what this pass adds where no edges overlap: 0.16 s for the 235 000 edges of a
// 115 000-vertex fuzz_svg input whose loops cross (a quarter of that read). Boxing edges by
// direction band and its neighbour (parallel edges only) was tried and saved nothing there.
Sets overlap_sets(const std::vector<LineEdge>& edges) {
  std::vector<Box> boxes;
  boxes.reserve(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    const LineEdge& e = edges[i];
    double lo[2] = {e.a.x, std::min(e.a.y, e.b.y)}, hi[2] = {e.b.x, std::max(e.a.y, e.b.y)};
    boxes.emplace_back(lo, hi, i);
  }
  Sets sets(edges.size());
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& p, const Box& q) {
    if (overlapping(edges[p.info()], edges[q.info()])) sets.unite(p.info(), q.info());
  });
  return sets;
}

// One set's pieces: between each two consecutive endpoints, the edges over it (those starting at
// or before it and ending at or after it) give their summed delta and rings.
std::vector<LineEdge> pieces(const std::vector<LineEdge>& edges, const std::vector<size_t>& set) {
  std::vector<Point> ends;
  for (size_t i : set) ends.insert(ends.end(), {edges[i].a, edges[i].b});
  std::sort(ends.begin(), ends.end(), before);
  ends.erase(std::unique(ends.begin(), ends.end(), [](Point p, Point q) { return p.x == q.x && p.y == q.y; }), ends.end());
  auto index = [&](Point p) { return static_cast<size_t>(std::lower_bound(ends.begin(), ends.end(), p, before) - ends.begin()); };
  struct Change {
    int delta = 0;
    std::vector<std::pair<int, int>> rings;  // (ring, +1 starting here or -1 ending here)
  };
  std::vector<Change> at_end(ends.size());
  for (size_t i : set) {
    const size_t from = index(edges[i].a), to = index(edges[i].b);
    at_end[from].delta += edges[i].delta;
    at_end[to].delta -= edges[i].delta;
    at_end[from].rings.push_back({edges[i].ring, +1});
    at_end[to].rings.push_back({edges[i].ring, -1});
  }
  std::vector<LineEdge> out;
  int delta = 0;
  std::map<int, int> over;  // ring -> edges of it over the current piece
  for (size_t t = 0; t + 1 < ends.size(); ++t) {
    delta += at_end[t].delta;
    for (const auto& [ring, change] : at_end[t].rings)
      if ((over[ring] += change) == 0) over.erase(ring);
    if (over.empty()) continue;  // no edge here (cannot happen in one set; kept safe)
    out.push_back({ends[t], ends[t + 1], delta, over.size() == 1 ? over.begin()->first : -2});
  }
  return out;
}

}  // namespace

std::vector<LineEdge> merge_overlaps(const std::vector<LineEdge>& edges) {
  Sets sets = overlap_sets(edges);
  std::map<size_t, std::vector<size_t>> members;  // root -> the set's edges, of sets of two or more
  for (size_t i = 0; i < edges.size(); ++i)
    if (const size_t root = sets.find(i); root != i) {
      auto& m = members[root];
      if (m.empty()) m.push_back(root);
      m.push_back(i);
    }
  if (members.empty()) return edges;
  std::vector<LineEdge> out;
  out.reserve(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    if (sets.find(i) != i) continue;  // in a set whose pieces went at its first edge
    const auto m = members.find(i);
    if (m == members.end()) {
      out.push_back(edges[i]);
      continue;
    }
    const std::vector<LineEdge> p = pieces(edges, m->second);
    out.insert(out.end(), p.begin(), p.end());
  }
  return out;
}

}  // namespace kerf::geometry::cgal
