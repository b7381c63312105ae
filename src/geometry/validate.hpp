// validate_outline: the hand-off from reading to planning. Every loop closed and simple
// enough to have an orientation, outer boundaries (even depth) counter-clockwise, holes
// (odd depth) clockwise, each loop in the part that lists it. Throws InvariantError; run
// it only where kInvariantsOn (it costs a pass over every point).
// Not here: input validation for users (build_outline throws GeometryError).
#pragma once

#include "geometry/outline.hpp"

namespace kerf::geometry {

void validate_outline(const Outline& outline);

}  // namespace kerf::geometry
