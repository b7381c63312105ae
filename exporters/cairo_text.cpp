// Text on a Cairo page (exporters/cairo_text.hpp).
#include "exporters/cairo_text.hpp"

#include "exporters/cairo_halo.hpp"

namespace kerf::exporters::typeset {
namespace {

double aligned_x(cairo_t* cr, double x, const std::string& s, Align a) {
  const double w = text_width(cr, s);
  if (a == Align::Centre) return x - 0.5 * w;
  if (a == Align::Right) return x - w;
  return x;
}

}  // namespace

void colour(cairo_t* cr, Rgb c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void font(cairo_t* cr, double size_pt, bool bold) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_pt);
}

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

double text(cairo_t* cr, double x, double y, const std::string& s, Rgb c, Align a) {
  colour(cr, c);
  cairo_move_to(cr, aligned_x(cr, x, s, a), y);
  cairo_show_text(cr, s.c_str());
  return text_width(cr, s);
}

void label(cairo_t* cr, double x, double y, const std::string& s, Rgb c, Align a) {
  x = aligned_x(cr, x, s, a);
  halo(cr, x, y, s);
  colour(cr, c);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

}  // namespace kerf::exporters::typeset
