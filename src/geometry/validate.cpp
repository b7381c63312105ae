#include "geometry/validate.hpp"

#include <string>

#include "geometry/invariant.hpp"
#include "geometry/ring.hpp"

namespace kerf::geometry {

void validate_outline(const Outline& outline) {
  for (size_t li = 0; li < outline.loops.size(); ++li) {
    const Loop& loop = outline.loops[li];
    const std::string name = "loop " + std::to_string(li) + " (" + loop.origin + ")";
    KERF_ASSERT(loop.points.size() >= 3, name + " has fewer than 3 points");
    const double area = signed_area(loop.points);
    KERF_ASSERT(loop.is_hole() ? area < 0 : area > 0,
                name + (loop.is_hole() ? " is a hole but not clockwise" : " is an outer boundary but not counter-clockwise"));
    KERF_ASSERT(loop.part >= 0 && static_cast<size_t>(loop.part) < outline.parts.size(), name + " has no part");
  }
  for (size_t pi = 0; pi < outline.parts.size(); ++pi) {
    const Part& part = outline.parts[pi];
    const std::string name = "part " + std::to_string(pi);
    KERF_ASSERT(part.outer >= 0 && static_cast<size_t>(part.outer) < outline.loops.size(), name + " has no outer loop");
    KERF_ASSERT(!outline.loops[static_cast<size_t>(part.outer)].is_hole(), name + "'s outer loop is a hole");
    for (int h : part.holes) {
      KERF_ASSERT(h >= 0 && static_cast<size_t>(h) < outline.loops.size(), name + " lists a missing hole");
      KERF_ASSERT(outline.loops[static_cast<size_t>(h)].is_hole(), name + " lists an outer boundary as a hole");
      KERF_ASSERT(outline.loops[static_cast<size_t>(h)].part == static_cast<int>(pi), name + "'s hole is in another part");
    }
  }
}

}  // namespace kerf::geometry
