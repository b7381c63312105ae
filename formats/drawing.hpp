// What every reader returns, the options readers take, and the one error type for bad input.
// Readers are free functions (see readers.hpp); they never print and never exit.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "formats/input_error.hpp"
#include "geometry/chain.hpp"
#include "geometry/outline.hpp"
#include "geometry/tolerance.hpp"

namespace kerf::formats {

enum class MeshOutline { Section, Silhouette };

struct ReadOptions {
  geometry::Tolerances tol;
  // DXF: keep only entities on these layers (empty = every layer).
  std::vector<std::string> layers;
  // Meshes: the plane z = slice_z for a cross-section (default: middle of the bounding box).
  std::optional<double> slice_z;
  MeshOutline mesh_outline = MeshOutline::Section;
  // Unit of unitless inputs (meshes; DXF with $INSUNITS 0): "mm", "cm", "m", "in", "ft".
  std::optional<std::string> units;
};

struct Drawing {
  std::string path;
  std::string format;               // "dxf", "svg" or "mesh"
  std::string units;                // what was assumed, for people: "in ($INSUNITS 1)"
  double mm_per_unit = 1.0;
  std::vector<std::string> warnings;  // skipped entities and assumptions, one line each
  geometry::Outline outline;
};


// mm per unit for "mm", "cm", "m", "in", "ft", "pt", "px" (96 per inch); nullopt otherwise.
std::optional<double> mm_per_named_unit(const std::string& unit);

// The common last step of every reader: chain pieces into loops, build the Outline,
// and turn geometry errors into InputErrors naming `file`. Empty drawings are errors.
geometry::Outline finish_outline(const std::string& file, std::vector<geometry::Piece> pieces,
                                 const geometry::Tolerances& tol);

}  // namespace kerf::formats
