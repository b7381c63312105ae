// Joins open pieces (lines, arcs, open polylines, mesh section segments) end to end into
// closed loops, whatever their order or direction.
// Not here: flattening curves (flatten.hpp) or orienting and nesting loops (outline.hpp).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/types.hpp"

namespace kerf::geometry {

// How the loops of one drawn element make the region it shows (geometry/region.hpp).
enum class Fill {
  Outline,  // line art (DXF, meshes, unfilled SVG shapes): nesting depth makes holes
  NonZero,  // a filled SVG element, fill-rule="nonzero" (the SVG default)
  EvenOdd,  // a filled SVG element, fill-rule="evenodd"
};

// A piece of boundary with a note saying where it came from ("LINE handle 2A", "path #p3").
// `group` numbers the drawn element for filled pieces (loops of one element share a rule).
struct Piece {
  Polyline points;
  std::string origin;
  Fill fill = Fill::Outline;
  int group = -1;
};

// A closed loop before orientation and nesting; points do not repeat the first at the end.
struct SourceLoop {
  Polyline points;
  std::string origin;
  Fill fill = Fill::Outline;
  int group = -1;
};

// An end of a chain that found no partner within the join tolerance.
struct OpenEnd {
  Point at;
  std::string origin;
};

class OpenChainError : public std::runtime_error {
 public:
  explicit OpenChainError(std::vector<OpenEnd> ends);
  const std::vector<OpenEnd>& ends() const { return ends_; }

 private:
  std::vector<OpenEnd> ends_;
};

// A chain of pieces whose ends found no partner: its points, start to end, and its two ends.
struct OpenChain {
  Polyline points;
  OpenEnd front;
  OpenEnd back;
};

struct Chains {
  std::vector<SourceLoop> loops;
  std::vector<OpenChain> open;
};

// Pieces whose own ends meet become loops alone; the rest are joined greedily at
// nearest ends within `join_tol` (loops joined from several pieces are Fill::Outline).
// Chains that do not close are returned in `open`.
Chains chain_pieces_keep_open(std::vector<Piece> pieces, double join_tol);

// As chain_pieces_keep_open, but throws OpenChainError listing every unmatched end.
std::vector<SourceLoop> chain_pieces(std::vector<Piece> pieces, double join_tol);

// The OpenChainError for these chains (both ends of each).
OpenChainError open_chain_error(const std::vector<OpenChain>& open);

}  // namespace kerf::geometry
