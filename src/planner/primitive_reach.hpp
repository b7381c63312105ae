// How far the blade can go from one pose along each pure Dubins primitive (a left arc, a right
// arc of radius rho, a straight line) before it is surely out of the waste, so that the link
// search (connect.cpp) turns a word away by its first or last segment without building it.
//
// Why it holds: WasteMap::path_in_waste passes a path only when every chord of it (within
// tol/2 of the arcs) is at most tol deep in material, so no point of a path it passes is
// deeper than 1.5 tol. A word whose first segment holds a point deeper than
// tuning::kReachDepthTols * tol (2 tol) therefore leaves the waste, and so does one whose last
// segment does. Where the sampled test would pass such a path (its segment test decides a
// piece in material by its midpoint's depth), the path does enter the material deeper than
// the promise, and turning it away is right.
//
// Use: one PrimitiveReach per end pose of a link (a start, or a goal looked at backwards),
// then leaves(solution) for each word before building it. Each primitive is sampled lazily,
// only as far as the longest segment asked about, and no farther than tuning::kReachSpanMm:
// the words it pays to turn away enter the material just after the pose.
// Not here: the middle segment, or any test that a word stays in waste (WasteMap's).
#pragma once

#include <array>

#include "planner/dubins.hpp"
#include "planner/tuning.hpp"
#include "planner/waste_map.hpp"

namespace kerf::planner {

class PrimitiveReach {
 public:
  // Start: words leaving `pose`, judged by their first segment. Goal: words arriving at
  // `pose`, judged by their last (each primitive driven backwards out of the pose).
  enum class End { Start, Goal };
  PrimitiveReach(const WasteMap& waste, Pose pose, double rho, End end);

  // True when the solution's first (Start) or last (Goal) segment surely leaves the waste.
  bool leaves(const DubinsSolution& solution);
  // True when a segment of this kind and length at this end surely leaves the waste. For a
  // Goal, `kind` is the segment's as the word drives it (into the pose).
  bool leaves(SegmentKind kind, double length);

 private:
  struct Ray {
    double next = tuning::kReachFirstMm;  // arc length of the next sample to take
    double out = INFINITY;                // arc length of the first sample deeper than the level
  };
  Point point_at(SegmentKind kind, double u) const;

  const WasteMap& waste_;
  Pose pose_;  // a Goal's pose is turned round: its primitives are driven forwards from it
  double sn_ = 0.0, cs_ = 1.0;  // of pose_.theta
  double rho_;
  End end_;
  double level_;  // mm: depth beyond which no point of a path in waste lies
  std::array<Ray, 3> rays_{};                   // by SegmentKind
  std::array<DubinsSegment, 3> primitives_{};   // by SegmentKind, from pose_
};

}  // namespace kerf::planner
