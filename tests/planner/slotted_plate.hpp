// A test drawing shared by the connect and waste-map tests: a 600 x 600 plate with a 60 mm
// slot 300 mm deep and a 100 mm square hole, so paths meet a dead end, a hole and open waste.
#pragma once

#include "geometry/outline.hpp"

namespace kerf::test {

inline geometry::Outline slotted_plate_with_hole() {
  const geometry::Polyline plate{{0, 0}, {270, 0}, {270, 300}, {330, 300}, {330, 0}, {600, 0}, {600, 600}, {0, 600}};
  const geometry::Polyline hole{{400, 400}, {500, 400}, {500, 500}, {400, 500}};
  return geometry::build_outline({{plate, "plate"}, {hole, "hole"}}, {});
}

}  // namespace kerf::test
