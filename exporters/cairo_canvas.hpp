// One Cairo page rendered to memory as SVG, PDF or PNG bytes, for the plan report and the
// kerf diff plot: both draw with the same code on every surface, only the surface differs.
// It owns the surface set-up, the error checks and the byte stream; it does NOT draw anything,
// pick a format from a file name, or write files (callers write the bytes atomically with
// formats/atomic_file.hpp).
#pragma once

#include <cairo.h>

#include <functional>
#include <string>

namespace kerf::exporters::canvas {

// A surface and its drawing context, owned together. Use: construct from a fresh surface
// (throws if Cairo could not make it), draw on `cr`, then finish() to flush the stream.
// `who` prefixes every error message, e.g. "report".
class Canvas {
 public:
  Canvas(cairo_surface_t* surface, std::string who);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_surface_t* surface() const { return surface_; }
  cairo_t* cr() const { return cr_; }
  // Throws std::runtime_error naming `who` and `what` unless status is success.
  void check(cairo_status_t status, const char* what) const;
  // Checks the drawing, finishes the surface (vector surfaces write their bytes now).
  void finish();

 private:
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  std::string who_;
};

// Draws one or more pages on a Canvas; a PDF page break is cairo_show_page(canvas.cr()).
using Draw = std::function<void(Canvas&)>;

// A one-page SVG of width x height pt, in pt units.
std::string svg_bytes(double width_pt, double height_pt, const std::string& who, const Draw& draw);

// A PDF with pages of width x height pt and the given title (creator "kerf"); the last page
// is shown after `draw` returns.
std::string pdf_bytes(double width_pt, double height_pt, const std::string& title, const std::string& who,
                      const Draw& draw);

// An RGB PNG of width x height pixels, the context scaled to pixels_per_pt so `draw` works in pt.
std::string png_bytes(int width_px, int height_px, double pixels_per_pt, const std::string& who,
                      const Draw& draw);

}  // namespace kerf::exporters::canvas
