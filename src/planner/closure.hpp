// The closure (paper IV.B): C = closing(Part, disc of radius 2*Rmin). A sample of the target
// curve is on the closure when a 2*Rmin disc in the waste touches the curve there: the blade
// can reach it and turn round in that disc. Beyond the paper, only discs in the waste the
// cut starts from count (the unbounded waste for an outer boundary, the largest connected
// part for a hole): a pocket the blade cannot get into is not "on closure".
// Not here: curvature or section types (sections.hpp).
#pragma once

#include <vector>

#include "planner/config.hpp"
#include "planner/sections.hpp"
#include "planner/waste_map.hpp"

namespace kerf::planner {

// Sets on_closure and disc_centre of every sample (samples of one loop, in loop order,
// with position and headings set).
void find_closure(std::vector<Sample>& samples, const WasteMap& waste, const PlannerConfig& cfg, bool is_hole);

// The closure's boundary near one loop, for reports: the loop itself where it is on the
// closure, and across inner stretches the envelope of the 2*Rmin disc sliding from the last
// on-closure sample to the next one.
geometry::Polyline closure_boundary(const LoopSections& secs, const WasteMap& waste, double r);

}  // namespace kerf::planner
