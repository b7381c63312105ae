// Outline generators for the scale benchmarks: five kinds of drawing, each made with a
// requested number of vertices, so that cost can be measured against size with the features
// held fixed. Deterministic (fixed seeds); units mm. Also writes them as SVG, DXF and STL
// files for the reader benchmarks.
// Not here: timing (scale_main.cpp, planner_bench.cpp), or any check that a plan is good.
//
// Use: make_loops(kind, n) -> SourceLoops; build_outline() turns them into an Outline.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/chain.hpp"

namespace kerf::bench {

enum class ShapeKind {
  Smooth,  // a 1 m blob: three lobes and a gentle bay, one loop
  Noisy,   // the same blob, radius perturbed by up to +-0.5 mm every ~3 mm (smoothly)
  Gear,    // a 0.8 m gear with 120 trapezoid teeth (hundreds of sections at Rmin 127)
  Text,    // glyph outlines from Cairo's text path (DejaVu Sans), letters with holes
  Sheet,   // 200 rectangular parts on a 20 x 10 grid, each with two holes
  Wavy,    // the Performance issue's example: a 1.8 m circle with 181 dips 2 to 12 mm deep,
           // meant for Rmin 20 (kerf plan --rmin 20); end to end only (tests/bench/scale.py)
};
// The kinds the planner and reader series run (wavy is not one: see above).
inline constexpr ShapeKind kAllShapeKinds[] = {ShapeKind::Smooth, ShapeKind::Noisy, ShapeKind::Gear,
                                               ShapeKind::Text, ShapeKind::Sheet};

std::string_view to_string(ShapeKind kind);
// Throws std::invalid_argument for an unknown name.
ShapeKind shape_kind(std::string_view name);

// The drawing with about `vertices` vertices in all (exactly, except that a kind with many
// loops has a floor: the sheet needs 14 per part). Loops are simple and do not cross.
std::vector<geometry::SourceLoop> make_loops(ShapeKind kind, std::size_t vertices);

// Writers for the reader benchmarks (plain text formats written directly; the readers under
// test must not write their own input). Throw std::runtime_error when the file cannot be
// written.
//   SVG: one <path> per loop, coordinates in mm (viewBox in mm).
//   DXF: one LINE entity per edge (the reader must chain them back into loops).
//   STL (binary): the loops' first loop extruded 10 mm, side walls and fan caps; meant for a
//   star-shaped loop (Smooth, Noisy, Gear), whose fan from the origin is valid.
void write_svg(const std::vector<geometry::SourceLoop>& loops, const std::string& path);
void write_dxf(const std::vector<geometry::SourceLoop>& loops, const std::string& path);
void write_stl(const std::vector<geometry::SourceLoop>& loops, const std::string& path);

}  // namespace kerf::bench
