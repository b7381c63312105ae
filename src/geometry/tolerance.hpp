// The tolerances that turn drawings into loops. One struct, passed down, never globals.
#pragma once

namespace kerf::geometry {

struct Tolerances {
  // Largest distance between a curve and the chords that replace it (mm).
  double chord = 0.01;
  // Ends closer than this are the same point when chaining pieces into loops (mm).
  double join = 0.01;
  // Coordinates beyond this magnitude are rejected as absurd (mm): 1000 km.
  double max_coordinate = 1e9;
};

// Points closer than this are one point: far below any tolerance a user sets.
inline double merge_eps(const Tolerances& tol) { return 0.01 * (tol.chord < tol.join ? tol.chord : tol.join); }

}  // namespace kerf::geometry
