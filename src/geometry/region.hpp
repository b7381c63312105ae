// From the loops a drawing's elements trace to loops that bound the region the drawing
// shows, before build_outline orients and nests them.
//
// Rules (docs/formats.md, "Loops and the filled region"):
//  - A loop that crosses or touches itself by less than the join tolerance (rounded
//    coordinates at a cusp, say) is snapped into a simple loop, in every mode, with a warning.
//  - LoopMode::AsDrawn stops there: loops that still cross are build_outline's error.
//  - LoopMode::Region (the default): Fill::Outline loops (line art) that cross or touch are
//    united, loops nested without crossing stay holes by depth. Filled SVG elements fill by
//    their own rule (nonzero, evenodd), and the region is the union of what every element
//    fills. Exact Boolean operations (an exact CGAL arrangement). One warning says how many
//    loops were merged and where. Where the region touches itself at a point (two squares
//    meeting at a corner), each side's corner is cut back along its edges by a quarter
//    of the join tolerance, so the loops no longer touch.
// Not here: chaining pieces (chain.hpp), orientation and nesting (outline.hpp).
#pragma once

#include <string>
#include <vector>

#include "geometry/chain.hpp"
#include "geometry/tolerance.hpp"

namespace kerf::geometry {

enum class LoopMode { Region, AsDrawn };

struct Resolution {
  std::vector<SourceLoop> loops;
  std::vector<std::string> warnings;  // one line each, for Drawing::warnings
  // False when no two edges of `loops` meet (except consecutive ones at their shared vertex):
  // build_outline may then skip its crossing check (CrossingCheck::KnownNone).
  bool loops_meet = true;
};

// Drawings whose loops neither cross nor touch and have no filled element come back
// unchanged (same loops, same points, same order), whatever the mode.
Resolution resolve_loops(std::vector<SourceLoop> loops, LoopMode mode, const Tolerances& tol);

// The loop snapped into a simple loop if it crosses or touches itself only by less than
// `tol` (every vertex within `tol` of the result); empty otherwise. For tests and callers
// that hold a single ring.
Polyline snap_small_self_crossings(const Polyline& ring, double tol);

}  // namespace kerf::geometry
