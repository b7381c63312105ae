// What every reader returns, the options readers take, and the one error type for bad input.
// Readers are free functions (see readers.hpp); they never print and never exit.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "formats/input_error.hpp"
#include "formats/isolated_call.hpp"
#include "geometry/chain.hpp"
#include "geometry/outline.hpp"
#include "geometry/point_budget.hpp"
#include "geometry/region.hpp"
#include "geometry/tolerance.hpp"

namespace kerf::formats {

enum class MeshOutline { Section, Silhouette };

// What to do with chains of pieces that do not close: refuse the drawing (a gap in an outline
// must not pass unseen), or plan the closed loops and warn once per skipped chain.
enum class OpenChains { Error, Skip };

struct ReadOptions {
  geometry::Tolerances tol;
  // DXF: keep only entities on these layers (empty = every layer).
  std::vector<std::string> layers;
  // Meshes: the plane z = slice_z for a cross-section (default: middle of the bounding box).
  std::optional<double> slice_z;
  MeshOutline mesh_outline = MeshOutline::Section;
  // Unit of unitless inputs (meshes; DXF with $INSUNITS 0): "mm", "cm", "m", "in", "ft".
  std::optional<std::string> units;
  OpenChains open_chains = OpenChains::Error;
  // The filled region (default) or the loops exactly as drawn (geometry/region.hpp).
  geometry::LoopMode loops = geometry::LoopMode::Region;
  // Meshes: assimp runs in a child process under these limits (formats/isolated_call.hpp).
  ChildLimits mesh_limits;
  // The points one drawing may flatten to (geometry/point_budget.hpp); lowered only by tests.
  size_t max_points = geometry::kMaxDrawingPoints;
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

// The common last step of every reader: chain pieces into loops (open chains as
// options.open_chains says), then finish_loops. Warnings are appended to `warnings`.
geometry::Outline finish_outline(const std::string& file, std::vector<geometry::Piece> pieces,
                                 const ReadOptions& options, std::vector<std::string>& warnings);

// Resolves loops into the region (options.loops), builds the Outline, and turns geometry
// errors into InputErrors naming `file`. Empty drawings are errors.
geometry::Outline finish_loops(const std::string& file, std::vector<geometry::SourceLoop> loops,
                               const ReadOptions& options, std::vector<std::string>& warnings);

// "skipped open chain from (x, y) mm [origin] to (x, y) mm [origin]".
std::string skipped_chain_warning(const geometry::OpenChain& chain);

}  // namespace kerf::formats
