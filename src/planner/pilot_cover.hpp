// Cuts what the main plan left uncut from pilot holes (`--pilot-holes auto`). A pilot hole
// is drilled in waste near an uncut stretch, clear of the part; the blade goes in there with
// whichever heading suits, reaches the stretch by a Dubins path arriving along the curve and
// follows the curve for as long as it bends no tighter than Rmin. The blade is lifted where
// each such cut ends. Holes are chosen greedily by curve cut per mm of travel, each counted
// with the cost of drilling it; stretches that no hole would cut a useful length of stay
// uncut (the coverage pass reports them).
// Not here: the main plan, the coverage report.
#pragma once

#include <vector>

#include "planner/config.hpp"
#include "planner/curve.hpp"
#include "planner/loop_cutter.hpp"
#include "planner/path_builder.hpp"
#include "planner/plan.hpp"
#include "planner/sections.hpp"
#include "planner/waste_map.hpp"

namespace kerf::planner {

// Appends the cuts to `path` (each starting a new cut) and returns the holes it drilled.
std::vector<PilotHole> cut_from_pilot_holes(const PlannerConfig& cfg, const WasteMap& waste,
                                            const std::vector<const LoopInput*>& loops, PathBuilder& path);

}  // namespace kerf::planner
