// The region of closed rings that do not meet, by nesting alone: no arrangement. Internal to
// winding.cpp (winding_boundary with RingContacts::None), which states the promise.
//
// Without contacts every face of the arrangement lies between one ring and the rings nested
// directly in it, so a ring's two sides have the windings W (just outside it: the sum of the
// orientations of the rings around it) and W + its own orientation; it is a boundary loop
// when the rule tells those apart. W comes from one sweep over x (the edge just below each
// ring's leftmost vertex). The loops come out as CGAL's arrangement gives them: its sweep
// creates an edge at the edge's xy-greater end, lower edges first at a shared end, and the
// boundary is read off edges in creation order. So a loop starts at its earliest edge's
// source (the loop running with the region on its left), and loops are ordered by that edge.
#pragma once

#include <vector>

#include "geometry/cgal/winding.hpp"

namespace kerf::geometry::cgal {

// Whether a face of winding number w is inside by the rule.
bool inside_by(WindingRule rule, int w);

std::vector<WindingLoop> nested_winding_boundary(const std::vector<Polyline>& rings, WindingRule rule);

}  // namespace kerf::geometry::cgal
