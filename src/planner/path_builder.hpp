// Accumulates the blade's path step by step and groups it into PathRuns at the end.
// Each step records the motion that arrives at its point. Not here: any decision.
#pragma once

#include <vector>

#include "planner/plan.hpp"

namespace kerf::planner {

class PathBuilder {
 public:
  struct Step {
    PathPoint pt;
    MoveKind kind = MoveKind::O;
    int section = -1;
    int dir = 1;
    int cut = 0;
    int exact = -1;  // index into exact_, for steps sampled from lines and arcs
  };

  bool empty() const { return steps_.empty(); }
  // Starts a new cut at `pose` (the first call, a pilot hole, or a plunge); ends the one
  // before it first, or replaces it if it only placed the blade.
  void begin_cut(const geometry::Pose& pose);
  // Ends the current cut: the blade is lifted out where it stops, so backing out of the
  // last dead end is dropped. Nothing may be appended to the cut afterwards.
  void end_cut();
  void step(const geometry::Pose& pose, double kappa, MoveKind kind, int section, int dir = 1,
            int exact = -1);
  // Forward along a Dubins path.
  void dubins(const DubinsPath& path, MoveKind kind, int section);
  // Retrace the steps at `indices` backwards; they must be the end of kerf_stack().
  void reverse_along(const std::vector<size_t>& indices);
  size_t last() const { return steps_.size() - 1; }
  // The kerf the blade may retrace from where it is: step indices from the start of the cut
  // to the current step, with every excursion it has already backed out of removed.
  const std::vector<size_t>& kerf_stack() const { return stack_; }
  const geometry::Pose& pose() const { return steps_.back().pt.pose; }
  const geometry::Pose& pose_at(size_t step) const { return steps_[step].pt.pose; }
  std::vector<PathRun> runs() const;

 private:
  std::vector<Step> steps_;
  std::vector<std::vector<DubinsSegment>> exact_;
  std::vector<size_t> stack_;
  int cut_ = -1;
  size_t cut_begin_ = 0;  // the step that placed the blade for the current cut
};

}  // namespace kerf::planner
