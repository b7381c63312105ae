// Cairo surfaces rendered to memory (exporters/cairo_canvas.hpp).
#include "exporters/cairo_canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <stdexcept>
#include <utility>

namespace kerf::exporters::canvas {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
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
  return bytes;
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
