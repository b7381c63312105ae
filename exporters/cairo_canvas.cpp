// Cairo surfaces rendered to memory (exporters/cairo_canvas.hpp).
#include "exporters/cairo_canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cctype>
#include <map>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace kerf::exporters::canvas {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Cairo names an SVG's groups "surfaceN" after a count of every surface the process has made,
// on any thread (each glyph halo of a PDF is one), so the same drawing came out with other ids
// after other work: a PDF rendered beside it, another file of `kerf plan -j 2`. The ids, where
// they are defined (id="surfaceN") and used (#surfaceN), are numbered again 1, 2, ... in the
// order they first appear: the same drawing gives the same bytes.
std::string numbered_surfaces(const std::string& svg) {
  static constexpr std::string_view kName = "surface";
  std::map<std::string_view, int> renamed;
  std::string out;
  out.reserve(svg.size());
  size_t copied = 0;
  for (size_t at = svg.find(kName); at != std::string::npos; at = svg.find(kName, at + kName.size())) {
    const size_t digits = at + kName.size();
    size_t end = digits;
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    if (end == digits || at == 0 || (svg[at - 1] != '"' && svg[at - 1] != '#')) continue;
    const std::string_view id(svg.data() + digits, end - digits);
    const int n = renamed.emplace(id, static_cast<int>(renamed.size()) + 1).first->second;
    out.append(svg, copied, digits - copied).append(std::to_string(n));
    copied = end;
  }
  return out.append(svg, copied, std::string::npos);
}

}  // namespace

Canvas::Canvas(cairo_surface_t* surface, std::string who) : surface_(surface), who_(std::move(who)) {
  check(cairo_surface_status(surface_), "cannot create the surface");
  cr_ = cairo_create(surface_);
  check(cairo_status(cr_), "cannot create the drawing context");
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

void Canvas::check(cairo_status_t status, const char* what) const {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(who_ + ": " + what + ": " + cairo_status_to_string(status));
}

void Canvas::finish() {
  check(cairo_status(cr_), "drawing failed");
  cairo_surface_finish(surface_);
  check(cairo_surface_status(surface_), "cannot finish the surface");
}

std::string svg_bytes(double width_pt, double height_pt, const std::string& who, const Draw& draw) {
  std::string bytes;
  Canvas c(cairo_svg_surface_create_for_stream(append, &bytes, width_pt, height_pt), who);
  cairo_svg_surface_set_document_unit(c.surface(), CAIRO_SVG_UNIT_PT);
  draw(c);
  c.finish();
  return numbered_surfaces(bytes);
}

std::string pdf_bytes(double width_pt, double height_pt, const std::string& title, const std::string& who,
                      const Draw& draw) {
  std::string bytes;
  Canvas c(cairo_pdf_surface_create_for_stream(append, &bytes, width_pt, height_pt), who);
  cairo_pdf_surface_set_metadata(c.surface(), CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(c.surface(), CAIRO_PDF_METADATA_CREATOR, "kerf");
  draw(c);
  cairo_show_page(c.cr());
  c.finish();
  return bytes;
}

std::string png_bytes(int width_px, int height_px, double pixels_per_pt, const std::string& who,
                      const Draw& draw) {
  Canvas c(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px), who);
  cairo_scale(c.cr(), pixels_per_pt, pixels_per_pt);
  draw(c);
  c.check(cairo_status(c.cr()), "drawing failed");
  cairo_surface_flush(c.surface());
  std::string bytes;
  c.check(cairo_surface_write_to_png_stream(c.surface(), append, &bytes), "cannot encode the PNG");
  return bytes;
}

}  // namespace kerf::exporters::canvas
