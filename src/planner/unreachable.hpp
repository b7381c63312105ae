// Unreachable stretches (paper IV, made precise: "report every unreachable interval"): the
// stretches of each loop the finished path does not pass within the coverage tolerance of,
// each with its points, why it is out of reach (from the section types there) and a remedy
// (a pilot hole in waste with room for a 2*Rmin disc, and a relief cut to it).
// Not here: cutting from pilot holes (pilot_cover.hpp).
#pragma once

#include <vector>

#include "planner/curve.hpp"
#include "planner/plan.hpp"
#include "planner/sections.hpp"
#include "planner/waste_map.hpp"

namespace kerf::planner {

struct LoopToReport {
  const Curve* curve = nullptr;
  const LoopSections* sections = nullptr;
};

// Appends an Unreachable to plan.unreachable for every uncovered stretch of every loop, in
// loop order. The loops' coverage, then the stretches' explanations (reason and remedy), are
// dealt out over plan.config.threads threads: the same stretches, reasons and remedies for any
// count. Rethrows what a thread threw (the caller's first) once all have ended.
void report_uncovered(Plan& plan, const std::vector<LoopToReport>& loops, const WasteMap& waste);

}  // namespace kerf::planner
