// Hand-off checks between the planner's stages (in the manner of PrusaSlicer's validate_*):
// what one stage promises the next, checked where kInvariantsOn (Debug builds, or
// KERF_INVARIANTS). Each throws InvariantError naming what broke.
// - validate_sections: sections -> solvers. Samples ascend along the loop; the runs cover
//   every sample once, in order, each of one type; O and C samples are on the closure with
//   their disc 2*Rmin away, I and S samples are not.
// - validate_plan: planner -> timing and exporters. Within a cut the path is continuous;
//   directions are +1 or -1; runs name real sections (links none); section orders are
//   distinct; links are real moves (never "direct").
// Not here: checking the plan against the drawing (src/check does that independently).
#pragma once

#include "planner/plan.hpp"
#include "planner/sections.hpp"

namespace kerf::planner {

void validate_sections(const LoopSections& secs, double curve_length, double rmin);
void validate_plan(const Plan& plan);

}  // namespace kerf::planner
