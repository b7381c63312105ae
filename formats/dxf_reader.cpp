// DXF reader. Three passes, each in its own file under formats/dxf/:
//  1. scanner.hpp: a strict check of the group stream (structure, numbers, counts), because
//     dxflib accepts anything; it records every entity so errors and warnings can name them.
//  2. collector.hpp: dxflib reads the entity data, each callback tied to its record of pass 1.
//  3. builder.hpp: model space is expanded through INSERTs into pieces in mm, flattened to the
//     chord tolerance (units.hpp gives mm per drawing unit), then chained and validated by
//     finish_outline.
// This file reads the file's bytes, runs the passes in order and says why when nothing is left
// to cut.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/dxf/builder.hpp"
#include "formats/dxf/collector.hpp"
#include "formats/dxf/scanner.hpp"
#include "formats/dxf/units.hpp"
#include "formats/read_file.hpp"
#include "formats/readers.hpp"

namespace kerf::formats {
namespace {

// Larger files are refused before they are read: dxflib and the scan hold several copies.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;

std::string read_text(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a drawing");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) throw InputError(path, "", "the file is larger than 1 GiB");
  return read_file_bytes(path, {"is a directory, not a drawing", "cannot be read: ", "read error"});
}

void check_tolerances(const std::string& path, const geometry::Tolerances& tol) {
  if (!(tol.chord > 0 && std::isfinite(tol.chord) && tol.join >= 0 && std::isfinite(tol.join) &&
        tol.max_coordinate > 0))
    throw InputError(path, "options", "chord and join tolerances must be positive finite numbers");
}

// Why a drawing gave no pieces: a layer filter that kept nothing, only degenerate curves, or
// nothing cuttable at all.
[[noreturn]] void refuse_empty(const std::string& path, const ReadOptions& options,
                               const dxf::Scan& scan, const dxf::Builder& builder) {
  if (!options.layers.empty() && builder.nothing_kept()) {
    std::string want, have;
    for (const std::string& l : options.layers) want += (want.empty() ? "" : ", ") + l;
    for (const std::string& l : scan.layers) have += (have.empty() ? "" : ", ") + l;
    throw InputError(path, "", "no entities on layer(s) " + want + "; the drawing has " + have);
  }
  const std::string skipped = builder.skipped_summary();
  if (const std::string degenerate = builder.degenerate_summary(); !degenerate.empty())
    throw InputError(path, "",
                     "nothing to cut: every curve has zero length or fewer than two vertices (" +
                         degenerate + ")");
  throw InputError(path, "",
                   "nothing to cut: no LINE, ARC, CIRCLE, ELLIPSE, polyline or SPLINE" +
                       (skipped.empty() ? std::string() : "; skipped " + skipped));
}

}  // namespace

Drawing read_dxf(const std::string& path, const ReadOptions& options) {
  check_tolerances(path, options.tol);
  const std::string text = read_text(path);
  const dxf::Scan scan = dxf::scan_groups(path, text);
  const dxf::Entities entities = dxf::collect_entities(path, text, scan);

  Drawing drawing;
  drawing.path = path;
  drawing.format = "dxf";
  drawing.mm_per_unit = dxf::resolve_units(path, options, entities.insunits, drawing);

  if (!scan.has_entities) throw InputError(path, "", "the drawing has no ENTITIES section");
  if (scan.model.empty()) throw InputError(path, "", "the drawing is empty: no entities");

  dxf::Builder builder(path, options, scan, entities.data, drawing);
  std::vector<geometry::Piece> pieces =
      builder.run(dxf::Affine::scale(drawing.mm_per_unit, drawing.mm_per_unit));
  if (pieces.empty()) refuse_empty(path, options, scan, builder);
  drawing.outline = finish_outline(path, std::move(pieces), options, drawing.warnings);
  return drawing;
}

}  // namespace kerf::formats
