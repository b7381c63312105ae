// The WasteMap's nearest-edge and edge-crossing queries over the target's edges: a 2-D
// bounding-volume hierarchy built in one pass, answering as geometry::cgal::SegmentTree does.
// The nearest point is the same projection (CGAL's formula, in two coordinates), and the
// crossing set comes from CGAL's own segment predicate, so depths and cuts are the same
// doubles; only among segments at exactly the same distance may the one named differ.
// Why not the SegmentTree: its 3-D AABB tree and the k-d tree of hints behind its nearest
// queries were a quarter of the whole planner on 10^5-vertex drawings (docs/performance.md).
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/cgal/segment_tree.hpp"

namespace kerf::planner {

class EdgeIndex {
 public:
  explicit EdgeIndex(std::vector<geometry::cgal::Segment> segments);

  bool empty() const { return segments_.empty(); }
  const std::vector<geometry::cgal::Segment>& segments() const { return segments_; }
  // The closest point of the nearest segment; call only when not empty().
  geometry::cgal::NearestSegment nearest(geometry::Point q) const;
  // Indices of the segments that the closed segment [a, b] meets (touching counts), in no
  // particular order.
  std::vector<size_t> intersected(geometry::Point a, geometry::Point b) const;
  // The same indices, in the same order, into `out` (cleared first): no allocation per query.
  void intersected(geometry::Point a, geometry::Point b, std::vector<size_t>& out) const;

 private:
  // An inner node holds both children's boxes, in floats rounded outwards (a box that only
  // grows keeps every bound a lower bound), so one cache line decides both children.
  struct Node {
    float x0[2], y0[2], x1[2], y1[2];
    uint32_t child[2];  // an inner node's index, or kLeaf | begin << kCountBits | count
  };
  static constexpr uint32_t kLeaf = 1u << 31, kCountBits = 4;
  struct Item {
    geometry::Point a, b;
    uint32_t index;  // into segments_
  };
  uint32_t build(uint32_t begin, uint32_t end, geometry::BBox& box);

  std::vector<geometry::cgal::Segment> segments_;
  std::vector<Node> nodes_;
  std::vector<Item> items_;  // segments in leaf order
  uint32_t root_ = 0;
  geometry::BBox root_box_;
};

}  // namespace kerf::planner
