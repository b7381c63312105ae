// The Outline: every later stage's model of the drawing. Loops are closed polylines in mm,
// outer boundaries counter-clockwise, holes clockwise, nested into parts by containment.
// Not here: reading files (formats/), or anything about the blade (planner/).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/chain.hpp"
#include "geometry/tolerance.hpp"
#include "geometry/types.hpp"

namespace kerf::geometry {

struct Loop {
  Polyline points;      // closed: the first point is not repeated at the end
  int depth = 0;        // how many other loops contain this one
  int parent = -1;      // innermost loop containing this one, -1 if none
  int part = -1;        // index into Outline::parts
  std::string origin;   // where the loop came from in the drawing
  bool is_hole() const { return depth % 2 == 1; }
};

// A part is an outer boundary (even depth) and the holes directly inside it.
struct Part {
  int outer = -1;
  std::vector<int> holes;
};

struct Outline {
  std::vector<Loop> loops;
  std::vector<Part> parts;
  BBox bbox() const;
};

// A drawing that cannot be a cutting outline: names the loop(s) and the point.
class GeometryError : public std::runtime_error {
 public:
  GeometryError(std::string where, std::string reason, Point at);
  const std::string& where() const { return where_; }
  const std::string& reason() const { return reason_; }
  Point at() const { return at_; }

 private:
  std::string where_;
  std::string reason_;
  Point at_;
};

// Whether build_outline must look for loops that cross. KnownNone: the caller has already
// found that no two edges meet except consecutive ones at their shared vertex (what
// resolve_loops reports as Resolution::loops_meet == false), so the check could find nothing.
enum class CrossingCheck { Run, KnownNone };

// Cleans (duplicate points, zero-length edges), validates (finite and sane coordinates,
// no degenerate, self-intersecting or mutually crossing loops), orients and nests loops.
// Throws GeometryError. An empty input gives an empty Outline; callers decide if that is bad.
Outline build_outline(std::vector<SourceLoop> loops, const Tolerances& tol,
                      CrossingCheck crossings = CrossingCheck::Run);

}  // namespace kerf::geometry
