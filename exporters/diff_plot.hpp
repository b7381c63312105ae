// The plot of `kerf diff` (docs/diff.md): one A4 landscape page with the planned path against
// the logged one, coloured by cross-track error with a scale in mm, the worst spots marked
// and numbered, the error against time, and the wheel speeds (feed-forward against commanded
// from a kerf-run log, as in the paper's figure 7C; commanded against actual from a truth
// log). One Cairo drawing function paints SVG, PDF and PNG surfaces alike, in the plan
// report's colours, font and page size. It draws what DiffResult holds; it computes no
// figures.
#pragma once

#include <optional>
#include <string>

#include "diff/figures.hpp"
#include "diff/log.hpp"
#include "diff/match.hpp"
#include "diff/output.hpp"

namespace kerf::exporters {

enum class DiffPlotFormat { Svg, Pdf, Png };

// By the file's extension (.svg, .pdf, .png, any case); nullopt for anything else.
std::optional<DiffPlotFormat> diff_plot_format(const std::string& path);

struct DiffPlotInput {
  const diff::PlanPath& plan;
  const diff::Log& log;
  const diff::DiffResult& result;
  const diff::DiffSource& source;
};

// The file's bytes. Throws std::runtime_error if Cairo fails.
std::string render_diff_plot(const DiffPlotInput& input, DiffPlotFormat format);

// Renders by the path's extension and writes atomically (formats/atomic_file.hpp): a failure
// leaves any old file as it was. Throws std::invalid_argument for an unknown extension,
// formats::WriteError, or std::runtime_error from Cairo.
void write_diff_plot(const std::string& path, const DiffPlotInput& input);

// The colour of an error of `mm` on a scale that ends at `scale_mm` (0-255 per channel), so
// tests can find it in the PNG.
struct PlotColour {
  int r = 0, g = 0, b = 0;
};
PlotColour diff_error_colour(double mm, double scale_mm);

// The scale's end for a peak error: the next 1, 2 or 5 x 10^k mm at or above it.
double diff_error_scale(double peak_mm);

// Where the paths are drawn on the page (pt, y down), for tests that look at the pixels.
struct PlotArea {
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;
};
PlotArea diff_map_area();

// PNG pixels per pt, as the plan report's.
inline constexpr double kDiffPngPixelsPerPoint = 2.0;

}  // namespace kerf::exporters
