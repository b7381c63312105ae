// Which points of a loop the blade's path passes near: the curve sampled at a fine, uniform
// arc-length step, each sample marked when some path segment comes within the tolerance.
// Not here: deciding what to do about the uncovered stretches.
#pragma once

#include <vector>

#include "planner/config.hpp"
#include "planner/curve.hpp"
#include "planner/plan.hpp"

namespace kerf::planner {

struct CoverageMask {
  double step = 0.0;         // arc length between samples (mm)
  std::vector<bool> covered;       // sample k sits at s = k * step
  std::vector<geometry::Point> at;  // where sample k is
  double s_of(size_t k) const { return step * static_cast<double>(k); }
};

// Coverage of `curve` by `path`, within tuning::kCoverageMeasured * coverage_tol: slightly stricter than the
// promise, so an independent checker agrees.
CoverageMask coverage_mask(const std::vector<PathRun>& path, const Curve& curve, const PlannerConfig& cfg);

// Marks the samples of `mask` within that tolerance of the polyline `pts`.
// Indices of the `targets` within `tol` of the polyline `pts` (a single point counts too).
std::vector<size_t> near_polyline(const std::vector<geometry::Point>& targets,
                                  const std::vector<geometry::Point>& pts, double tol);

// A maximal run of uncovered samples, cyclic: `count` samples from `first`.
struct Stretch {
  size_t first = 0, count = 0;
};
// Every uncovered stretch of a cyclic mask, in order from the first covered sample; the
// whole mask as one stretch when nothing is covered.
std::vector<Stretch> uncovered_stretches(const std::vector<bool>& covered);

// Returns how many were not marked before.
size_t mark_covered(CoverageMask& mask, const std::vector<geometry::Point>& pts, const PlannerConfig& cfg);

}  // namespace kerf::planner
