// Which closed rings cross, overlap or touch one another or themselves: every such pair, not
// only the first (cgal/crossings.hpp stops at the first point, for validation). Exact
// predicates on the double coordinates, candidate edges from CGAL's box intersection.
// Not here: what to do about a contact (geometry/region.hpp decides).
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/types.hpp"

namespace kerf::geometry::cgal {

struct Contacts {
  // Ring r meets itself other than at the vertex two consecutive edges share.
  std::vector<bool> self;
  // Pairs (a, b), a < b, of rings that meet; each pair once, with a point where they meet.
  struct Pair {
    size_t a = 0;
    size_t b = 0;
    Point at;
  };
  std::vector<Pair> pairs;
  std::vector<Point> self_at;  // a point of each self-contact (meaningful where self[r])
  // Some ring of three points lies on one line, so its edges overlap. Not in `self`: such a
  // ring encloses nothing, and build_outline refuses it; but its edges do meet.
  bool flat_triangle = false;
  // No two edges meet except consecutive edges of a ring at the vertex they share.
  bool none() const;
};

// Rings are closed (the first point is not repeated) and have no zero-length edges.
Contacts find_contacts(const std::vector<Polyline>& rings);

// Whether find_contacts finds a ring that meets itself or another (a flat triangle aside), by
// the same exact predicates, boxing runs of `run` >= 1 consecutive edges for CGAL's box
// intersection and testing their edges pairwise. It stops at the first contact; find_contacts
// runs it first (with run = kContactRun in contacts.cpp), and its full pass only when it says yes.
bool any_contact(const std::vector<Polyline>& rings, size_t run);

}  // namespace kerf::geometry::cgal
