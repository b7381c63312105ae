// Typed settings of the section planner. Units: mm, radians.
#pragma once

namespace kerf::planner {

enum class PilotHoles {
  Report,  // report unreachable stretches with a proposed pilot hole; do not use it
  Auto,    // drill proposed pilot holes and plan from them
};

struct PlannerConfig {
  double rmin = 127.0;        // blade's minimum turning radius (mm)
  double kerf = 0.0;          // kerf width (mm); the path runs kerf/2 into waste
  PilotHoles pilot_holes = PilotHoles::Report;
  // Radius of a drilled pilot hole (mm): its centre keeps this far from the part.
  double pilot_hole_radius = 5.0;
  bool blade_can_lift = false;  // travel between loops may cross material when lifted
  // Arc-length step of the resampled target curve (mm); 0 = automatic (Rmin/50, at most
  // perimeter/64, at least 0.2 mm): fine enough that chords stay on the curve.
  double sample_step = 0.0;
  // A point of the curve counts as cut when the path passes within this distance (mm).
  double coverage_tol = 0.25;
  // The path may graze material by this much (mm): flattening and rounding noise.
  double waste_tol = 0.02;
  // Sections shorter than this (mm) are merged into their neighbours (hysteresis).
  double min_section = 1.0;
  // Saw-tooth pitch of S sections (mm): where no branch cuts more than this much of the
  // curve, the next branch aims this far on and the gap between is reported unreachable.
  // Negative: the sample step. 0: branch until every reachable point is cut (costly).
  double tooth_pitch = -1.0;
  // Vertices turning more than this (radians) are corners, not flattened curve.
  double corner_angle = 0.1745;
  // Threads that explain the unreachable stretches side by side (each with its own fork of
  // the waste map); 1: the caller's alone. The plan is the same for any count.
  unsigned threads = 1;
};

}  // namespace kerf::planner
