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

 private:
  struct Node {
    double x0, y0, x1, y1;  // bounding box
    uint32_t begin, end;    // leaf: its slice of items_
    uint32_t child;         // internal: children at child and child + 1; 0 for a leaf
  };
  struct Item {
    geometry::Point a, b;
    uint32_t index;  // into segments_
  };
  void build(uint32_t node, uint32_t begin, uint32_t end, std::vector<uint32_t>& order);

  std::vector<geometry::cgal::Segment> segments_;
  std::vector<Node> nodes_;
  std::vector<Item> items_;  // segments in leaf order
};

}  // namespace kerf::planner
