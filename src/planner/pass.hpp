// A pass: where the curve bends towards the material tighter than Rmin, the circle of
// radius Rmin tangent to it at a point and bending the same way clears the curve on both
// sides of that point, so a blade moving along it cuts a stretch rather than a point.
// Not here: how the blade gets onto the circle.
#pragma once

#include "planner/dubins.hpp"
#include "planner/waste_map.hpp"

namespace kerf::planner {

// The circle past the tangent pose `at` (heading along the curve; `side` +1 when the
// material is on the left), for as long as it stays in waste, trimmed to where it last
// comes within `cover` of a boundary. Length 0 when it leaves waste at once.
DubinsSegment pass_beyond(const Pose& at, int side, const WasteMap& waste, double rmin, double cover);

// An arc of signed curvature `kappa` (0: a line) from `from`, `length` long.
DubinsSegment arc_from(const Pose& from, double kappa, double length);
// A one-segment DubinsPath, so a single arc or line travels where paths do.
DubinsPath as_path(const DubinsSegment& seg);

}  // namespace kerf::planner
