// Ring edges that overlap along one line, replaced by the pieces between their endpoints before
// the exact arrangement of crossing rings (winding.cpp). CGAL's sweep merges overlapping curves
// itself, but its cost grows with the cube of how many lie on one another: 200 copies of a
// rectangle's edges took 0.55 s and 400 took 4.5 s (CAD drawings repeat entities, and fuzz_svg
// found a 6 KB SVG whose mangled path runs back and forth along a few lines: 0.18 s in Release,
// 13 s in the sanitized build). Merged first, they cost what one copy does.
// Plain types in and out, no CGAL headers. Not here: edges that cross or touch without
// overlapping (the arrangement's), and windings.
#pragma once

#include <vector>

#include "geometry/types.hpp"

namespace kerf::geometry::cgal {

// A ring edge from a to b, a before b in (x, y) order; delta +1 when its ring runs from a to b,
// -1 when it runs back. ring: the ring it comes from, or -2 for a piece of several rings' edges.
struct LineEdge {
  Point a;
  Point b;
  int delta = 0;
  int ring = -1;
};

// Each set of edges that overlap along one line (collinear and sharing more than a point, with
// one another or through others of the set) becomes the pieces between its consecutive
// endpoints, each with the summed delta of the set's edges over it, and their ring when they
// all come from one (else -2): what CGAL's own merge of overlapping curves gives (winding.cpp's
// MergeData), pieces whose deltas cancel included. The pieces take the place of the set's first
// edge; every other edge is kept as it is, in order. Exact: orientation predicates and
// comparisons of the doubles, and the pieces' ends are the edges' own.
std::vector<LineEdge> merge_overlaps(const std::vector<LineEdge>& edges);

}  // namespace kerf::geometry::cgal
