// Where the blade may go: the waste side of every loop of the target. Answers "how deep in
// material is this point" and "does this segment or path stay in waste".
// Not here: which waste is reachable (closure.hpp) or any path planning.
#pragma once

#include <memory>
#include <vector>

#include "geometry/outline.hpp"
#include "planner/dubins.hpp"

namespace kerf::planner {

class EdgeIndex;
class DepthGrid;
class DepthMemo;

// Not thread-safe: probes fill a cache (one map, one thread). A second thread probes a
// fork(), which shares the edges and answers the same.
class WasteMap {
 public:
  // `tol`: how far a path may graze into material (mm) before it counts as entering it.
  WasteMap(const geometry::Outline& target, double tol);
  ~WasteMap();
  WasteMap(WasteMap&&) noexcept;
  // A map over the same edges (shared, not copied) with empty caches of its own. Its answers
  // are this map's: a cache holds what a query computes, and changes no answer.
  WasteMap fork() const;

  // Distance to the nearest boundary, positive inside material, negative in waste (mm).
  double depth(geometry::Point q) const;
  // Unsigned distance to the nearest boundary (mm).
  double clearance(geometry::Point q) const;
  bool in_waste(geometry::Point q) const { return !beyond_tol(q); }
  // Bounds lo <= depth(q) <= hi that decide depth(q) > level: from the grid when a cell
  // decides it (no nearest-edge query of q's own), else lo = hi = the exact depth.
  struct DepthBounds {
    double lo, hi;
  };
  DepthBounds depth_bounds(geometry::Point q, double level) const;
  bool deeper_than(geometry::Point q, double level) const { return depth_bounds(q, level).lo > level; }
  // An upper bound on depth(q): from the grid when a cell shows it below `below`, else the
  // exact depth (or a stored one).
  double depth_at_most(geometry::Point q, double below) const;
  // True when the segment never goes deeper than tol into material. `an_end_in_waste`: the
  // caller knows the depth at a or at b is below zero, so a segment that meets no edge lies
  // wholly on the waste side and needs no depth probe.
  bool segment_in_waste(geometry::Point a, geometry::Point b, bool an_end_in_waste = false) const;
  struct SegmentTest {
    bool in_waste;     // segment_in_waste's answer
    bool met_no_edge;  // the segment meets no edge: all of it lies on one side
  };
  SegmentTest test_segment(geometry::Point a, geometry::Point b, bool an_end_in_waste) const;
  bool polyline_in_waste(const std::vector<geometry::Point>& pts) const;
  // True when no pose's point is deeper than tol into material.
  bool points_in_waste(const std::vector<geometry::Pose>& probes) const;
  bool path_in_waste(const DubinsPath& path) const;
  double tolerance() const { return tol_; }

 private:
  bool beyond_tol(geometry::Point q) const { return deeper_than(q, tol_); }
  template <class Probes>
  bool probes_in_waste(const Probes& probes) const;
  double exact_depth(geometry::Point q) const;
  struct Edge {
    size_t prev, next;  // neighbouring edges in the same loop
  };
  struct Edges;
  static std::shared_ptr<const Edges> edges_of(const geometry::Outline& target);
  WasteMap(std::shared_ptr<const Edges> edges, double tol);
  std::shared_ptr<const Edges> edges_;  // the target's edges and their neighbours, never changed
  std::unique_ptr<DepthGrid> grid_;  // caches of exact depths: filled by const probes
  std::unique_ptr<DepthMemo> memo_;
  double tol_;
  mutable std::vector<std::vector<size_t>> middle_out_;  // probe orders by count, made once
  // Scratch of probes_in_waste and test_segment, kept so that a probe allocates nothing.
  struct Disc {
    geometry::Point c;
    double r;
    double s;     // arc length of c along the path (PathProbes)
    double sure;  // r less the skip margin
  };
  mutable std::vector<Disc> discs_;
  mutable std::vector<size_t> met_;
  mutable std::vector<double> cuts_;
};

}  // namespace kerf::planner
