// Plans one loop (paper IV.D and IV.E): splits it into chains between S runs, asks the
// S solver for branches, orders the chains and dispatches each stretch to its solver:
// O and I samples are followed, C runs go to c_section, dead ends to i_section (which cuts
// the S branches hung on them). A loop without S sections is one pass round from an O
// sample. Appends the loop's cut to a PathBuilder.
// Not here: the solvers themselves, classification (sections.hpp), links (connect.hpp), the
// order of loops and parts (section_planner.cpp).
//
// Use: construct once per plan with the config, waste map and link context; call plan()
// for each loop with its LoopInput, the path so far and a `reach` callback that brings the
// blade to the loop's first pose.
#pragma once

#include <functional>
#include <vector>

#include "planner/loop_cutter.hpp"

namespace kerf::planner {

enum class LoopOutcome { Planned, NoEntry };

class LoopPlanner {
 public:
  LoopPlanner(const PlannerConfig& cfg, const WasteMap& waste, const ConnectContext& ctx)
      : cfg_(cfg), waste_(waste), ctx_(ctx) {}

  // `reach(pose)` brings the blade to the loop's start pose (starting a cut, or linking from
  // where it is) and returns false if it cannot. Returns NoEntry if no start pose works.
  LoopOutcome plan(const LoopInput& in, PathBuilder& path, const LoopBookkeeping& book,
                   const std::function<bool(const geometry::Pose&)>& reach) const;

 private:
  const PlannerConfig& cfg_;
  const WasteMap& waste_;
  const ConnectContext& ctx_;
};

}  // namespace kerf::planner
