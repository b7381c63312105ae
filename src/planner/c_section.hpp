// C sections (paper IV.D): on the closure but tighter than Rmin, so the blade cannot follow
// them. Each stretch is cut by tangent touches, short straight cuts that stay within the
// coverage tolerance of the curve, joined by Dubins loops in the waste; a corner is touched
// exactly, arriving along one edge and leaving along the other.
// Not here: how the blade gets to the section or leaves the loop (order.hpp, connect.hpp).
#pragma once

#include <optional>
#include <vector>

#include "planner/loop_cutter.hpp"

namespace kerf::planner {

// One touch: the blade arrives at `entry` and leaves at `exit`. A straight touch runs from
// entry to exit along their common heading; a corner touch has entry == exit in position
// and turns there (in waste, by a loop).
struct Touch {
  geometry::Pose entry, exit;
  bool corner = false;
};

// The touches that cut `run` (consecutive samples, in cutting order, heading `dir`) when
// the blade is at `current`: each within `cover` of the curve, as long as the curve's
// curvature allows and at most `max_half` either side of its sample, and in waste.
std::vector<Touch> c_section_touches(const std::vector<Sample>& run, int dir, const geometry::Pose& current,
                                     const WasteMap& waste, double cover, double max_half);

// Cuts the C run `cs` (sample indices in cutting order, heading dir) and links to sample
// `next`, if any. False when the link to `next` cannot be made.
bool cut_c_section(LoopCutter& cut, const std::vector<size_t>& cs, std::optional<size_t> next, int dir);

}  // namespace kerf::planner
