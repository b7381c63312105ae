// The boundary of the region that a winding-number rule picks out of closed rings, through an
// exact CGAL arrangement of the rings' edges (or their nesting, when they do not meet).
// Plain types in and out, no CGAL headers.
// Not here: deciding which rings to pass (geometry/region.hpp does that for drawings,
// geometry/offset.hpp for raw offset curves).
#pragma once

#include <vector>

#include "geometry/offset.hpp"
#include "geometry/types.hpp"

namespace kerf::geometry::cgal {

// Which winding numbers w (as the rings run, counter-clockwise counts +1) are inside.
enum class WindingRule {
  Positive,  // w >= 1: the union of counter-clockwise rings
  NonZero,   // w != 0: SVG fill-rule="nonzero"
  EvenOdd,   // w odd: SVG fill-rule="evenodd", and nesting depth for rings that do not cross
};

// Every boundary loop of the region, with the region on its left (outer boundaries
// counter-clockwise, holes clockwise). Vertices are the rings' own vertices plus the crossing
// points, within a few units in the last place: the double is the lazy kernel's interval, not
// its exact value rounded, so the order of a segment's ends can change its last digit (the
// arrangement takes each edge as its ring runs, winding.cpp). Collinear vertices are kept. Edges where the region is
// on both sides or on neither (spikes, overlapping edges that cancel) vanish. Where the region
// touches itself at a point, that vertex appears in two loops (or twice in one).
//
// RingContacts::None is a promise that no two edges meet except consecutive edges of one ring
// at the vertex they share (no crossing, touching, overlap or fold-back; cgal::find_contacts
// finds none): the region then follows from nesting and orientation alone, without an
// arrangement (cgal/winding_nested.hpp), with the same loops in the same order from the same
// first vertex, in O(n log n) with a small constant. A broken promise gives a wrong region.
enum class RingContacts { Unknown, None };
std::vector<WindingLoop> winding_boundary(const std::vector<Polyline>& rings, WindingRule rule,
                                          RingContacts contacts = RingContacts::Unknown);

}  // namespace kerf::geometry::cgal
