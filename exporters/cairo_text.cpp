// Text on a Cairo page (exporters/cairo_text.hpp).
#include "exporters/cairo_text.hpp"

#include "exporters/cairo_halo.hpp"

namespace kerf::exporters::typeset {
namespace {

// Where a string w wide starts for the alignment.
double aligned_x(double x, double w, Align a) {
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

// The width is measured once (it was twice, and once more for nothing when left aligned:
// the sheet's 190 pages of tables set 68 k cells).
double text(cairo_t* cr, double x, double y, const std::string& s, Rgb c, Align a) {
  const double w = text_width(cr, s);
  colour(cr, c);
  cairo_move_to(cr, aligned_x(x, w, a), y);
  cairo_show_text(cr, s.c_str());
  return w;
}

void label(cairo_t* cr, double x, double y, const std::string& s, Rgb c, Align a) {
  if (a != Align::Left) x = aligned_x(x, text_width(cr, s), a);
  halo(cr, x, y, s);
  colour(cr, c);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

void GlyphRun::add(double x, double y, const std::string& s, Align a) {
  cairo_scaled_font_t* font = cairo_get_scaled_font(cr_);
  cairo_glyph_t* glyphs = nullptr;
  int count = 0;
  if (cairo_scaled_font_text_to_glyphs(font, 0.0, y, s.c_str(), -1, &glyphs, &count, nullptr, nullptr, nullptr) !=
      CAIRO_STATUS_SUCCESS)
    return;
  cairo_text_extents_t e;
  cairo_scaled_font_glyph_extents(font, glyphs, count, &e);
  const double start = aligned_x(x, e.x_advance, a);
  for (int i = 0; i < count; ++i) glyphs_.push_back({glyphs[i].index, glyphs[i].x + start, glyphs[i].y});
  cairo_glyph_free(glyphs);
}

void GlyphRun::show(Rgb c) {
  if (glyphs_.empty()) return;
  colour(cr_, c);
  cairo_show_glyphs(cr_, glyphs_.data(), static_cast<int>(glyphs_.size()));
  glyphs_.clear();
}

}  // namespace kerf::exporters::typeset
