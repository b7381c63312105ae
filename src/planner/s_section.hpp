// S sections (paper IV.D): inside the closure and tighter than Rmin, so the blade can
// neither follow them nor turn next to them. Each point is reached by a branch: a move
// that leaves a pose of a neighbouring trajectory (an anchor), ends on the curve, stops and
// is retraced. Branches are single arcs of radius >= Rmin tangent to the anchor pose, Dubins
// paths to a corner along the bisector of its waste wedge, or passes: a Dubins approach onto
// the circle of radius Rmin tangent to a stretch that bends towards the material, which cuts
// the curve on both sides of the tangent point. Branches may leave from chosen branches too
// (sub-branches: a blade that has cut into a thin wedge reaches its sides from there).
// Not here: cutting the anchors themselves (i_section.hpp) or coverage reporting.
//
// Use: fill SSectionInput with the run's samples, pass the anchors' poses, call
// plan_s_section; hang each AnchoredBranch on its anchor at its pose, and when the blade is
// at that pose, cut_branch() cuts the branch and its sub-branches and backs out.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "planner/loop_cutter.hpp"

namespace kerf::planner {

// Legs driven one after the other from an anchor pose, then retraced; sub-branches leave
// from poses of this one (index into branch_poses(legs)).
struct Branch {
  std::vector<DubinsPath> legs;
  int section = -1;
  std::vector<std::pair<size_t, Branch>> subs;
};

// Poses along the legs at which sub-branches may leave (tuning::kBranchPoseStep apart).
std::vector<geometry::Pose> branch_poses(const std::vector<DubinsPath>& legs);

// The arc of radius >= rmin (or the line) tangent to `from` that ends on `to`; none when
// `to` is behind `from` or the arc would be tighter than rmin.
std::optional<DubinsSegment> tangent_arc(const geometry::Pose& from, geometry::Point to, double rmin);

// A trajectory branches may leave from, as poses in the order the blade passes them.
struct BranchAnchor {
  std::vector<geometry::Pose> poses;
};

struct AnchoredBranch {
  size_t anchor = 0;  // index into the anchors
  size_t pos = 0;     // index into that anchor's poses
  Branch branch;
};

struct SSectionInput {
  const Curve* curve = nullptr;
  std::vector<Sample> run;  // the S run's samples, in loop order
  int section = -1;
  double step = 0.0;        // the loop's sample step (mm)
};

// The branches that cut the run. What no branch reaches is left for the coverage pass.
std::vector<AnchoredBranch> plan_s_section(const SSectionInput& in, const std::vector<BranchAnchor>& anchors,
                                           const PlannerConfig& cfg, const WasteMap& waste);

// Cuts `b` from where the blade is (the pose it was planned from), its sub-branches on the
// way out, and backs out along it.
void cut_branch(LoopCutter& cut, const Branch& b);

}  // namespace kerf::planner
