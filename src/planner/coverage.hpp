// Which points of a loop the blade's path passes near: the curve sampled at a fine, uniform
// arc-length step, each sample marked when some path segment comes within the tolerance.
// Not here: deciding what to do about the uncovered stretches.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "geometry/cgal/segment_tree.hpp"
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

// The blade's whole path, asked for the coverage of each loop in turn. Build it once per
// path: a structure per loop made the sheet of 200 parts (600 loops) spend minutes rebuilding
// the same one (docs/performance.md). The path's segments sit in a bucket grid of cells about
// the tolerance wide, so a sample looks only at the few segments near it; the nearest-segment
// tree, which decides the rare sample within rounding of the tolerance, is built only then.
// Usage: PathCoverage cov(path, cfg); then cov.mask(curve) for every loop, from any number of
// threads at once (the tree is built once, by whichever asks first). It does not follow later
// changes to the path.
class PathCoverage {
 public:
  PathCoverage(const std::vector<PathRun>& path, const PlannerConfig& cfg);
  ~PathCoverage();
  // Coverage of `curve` by the path, within tuning::kCoverageMeasured * coverage_tol: slightly
  // stricter than the promise, so an independent checker agrees.
  CoverageMask mask(const Curve& curve) const;

 private:
  // One sample's answer from the grid: whether some segment is within tol of q, as the
  // nearest-segment query would say; the segment that covers it; and, when none in its cell
  // does, how much farther than tol (less a margin) the nearest one is.
  struct Scan {
    bool covered = false;
    uint64_t cell = 0;
    uint32_t hit = UINT32_MAX;  // the covering segment, or none
    double clear = 0.0;         // mm; > 0 only for an uncovered sample decided by the grid
  };
  Scan scan(geometry::Point q, double tol, uint32_t hint) const;
  std::optional<uint64_t> cell_at(geometry::Point q) const;  // q's grid cell; none past 32-bit indices
  bool exactly_covered(geometry::Point q, double tol) const;
  // Debug builds: every sample as a scan of its cell alone, without the hint or the skip, says.
  void validate_mask(const CoverageMask& mask, double tol) const;
  // Files the piece [a, b] of a segment in every cell within `grow` of its box; false when a
  // cell index would not fit.
  bool file(uint32_t segment, geometry::Point a, geometry::Point b, double grow);
  struct Bucket {
    uint64_t cell;
    uint32_t segment;
  };
  std::vector<geometry::cgal::Segment> segs_;
  std::vector<Bucket> buckets_;  // every cell a segment comes within tol of, by slot
  std::vector<uint32_t> slot_start_;  // slot h holds buckets_[slot_start_[h], slot_start_[h + 1])
  size_t slot_mask_ = 0;
  size_t slot_of(uint64_t cell) const;
  double cell_ = 0.0;
  bool gridded_ = false;  // false: every sample asks the tree
  mutable std::unique_ptr<geometry::cgal::SegmentTree> tree_;  // built when first needed
  mutable std::once_flag tree_built_;
  PlannerConfig cfg_;
};

// PathCoverage(path, cfg).mask(curve): for one loop alone.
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
