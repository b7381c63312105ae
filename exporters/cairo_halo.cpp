// Glyph halos as reusable forms on PDF surfaces (cairo_halo.hpp).
#include "exporters/cairo_halo.hpp"

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "exporters/palette.hpp"

namespace kerf::exporters::typeset {
namespace {

// One bounded recording surface per glyph of a scaled font, holding that glyph's outline
// stroked white at the origin. Cairo's PDF surface writes a recording surface painted again
// (the same surface) as one Form XObject for the whole document.
class GlyphHalos {
 public:
  GlyphHalos() = default;
  GlyphHalos(const GlyphHalos&) = delete;
  GlyphHalos& operator=(const GlyphHalos&) = delete;
  ~GlyphHalos() {
    for (auto& [key, form] : forms_)
      if (form) cairo_surface_destroy(form);
    for (cairo_scaled_font_t* f : fonts_) cairo_scaled_font_destroy(f);
  }

  // The form of glyph `index` of `font`, or null for a glyph without ink (a space).
  cairo_surface_t* form(cairo_scaled_font_t* font, unsigned long index) {
    const auto key = std::make_pair(font, index);
    if (auto it = forms_.find(key); it != forms_.end()) return it->second;
    // The font is held, so that its address names the same font for the document's life.
    if (fonts_.empty() || fonts_.back() != font) fonts_.push_back(cairo_scaled_font_reference(font));
    return forms_[key] = draw(font, index);
  }

 private:
  static cairo_surface_t* draw(cairo_scaled_font_t* font, unsigned long index) {
    cairo_glyph_t glyph{index, 0.0, 0.0};
    cairo_text_extents_t ink;
    cairo_scaled_font_glyph_extents(font, &glyph, 1, &ink);
    if (ink.width <= 0.0 || ink.height <= 0.0) return nullptr;
    const double pad = kHaloWidth;  // more than the half width and the round joins' reach
    cairo_rectangle_t box{std::floor(ink.x_bearing - pad), std::floor(ink.y_bearing - pad),
                          std::ceil(ink.width + 2 * pad) + 1.0, std::ceil(ink.height + 2 * pad) + 1.0};
    cairo_surface_t* form = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &box);
    cairo_t* cr = cairo_create(form);
    cairo_set_scaled_font(cr, font);
    cairo_glyph_path(cr, &glyph, 1);
    cairo_set_source_rgb(cr, palette::kWhite.r, palette::kWhite.g, palette::kWhite.b);
    cairo_set_line_width(cr, kHaloWidth);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
    cairo_destroy(cr);
    return form;
  }

  std::map<std::pair<cairo_scaled_font_t*, unsigned long>, cairo_surface_t*> forms_;
  std::vector<cairo_scaled_font_t*> fonts_;
};

const cairo_user_data_key_t kHalosKey{};

GlyphHalos& halos_of(cairo_surface_t* surface) {
  if (void* h = cairo_surface_get_user_data(surface, &kHalosKey)) return *static_cast<GlyphHalos*>(h);
  auto* h = new GlyphHalos;
  cairo_surface_set_user_data(surface, &kHalosKey, h, [](void* p) { delete static_cast<GlyphHalos*>(p); });
  return *h;
}

void stroked_outline(cairo_t* cr, double x, double y, const std::string& s) {
  cairo_move_to(cr, x, y);
  cairo_text_path(cr, s.c_str());
  cairo_set_source_rgb(cr, palette::kWhite.r, palette::kWhite.g, palette::kWhite.b);
  cairo_set_line_width(cr, kHaloWidth);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

}  // namespace

void halo(cairo_t* cr, double x, double y, const std::string& s) {
  cairo_surface_t* target = cairo_get_target(cr);
  cairo_matrix_t m;
  cairo_get_matrix(cr, &m);
  // The forms are drawn in the page's own units: a scaled or turned page gets the outline.
  const bool unscaled = m.xx == 1.0 && m.yy == 1.0 && m.xy == 0.0 && m.yx == 0.0;
  if (cairo_surface_get_type(target) != CAIRO_SURFACE_TYPE_PDF || !unscaled) return stroked_outline(cr, x, y, s);
  cairo_scaled_font_t* font = cairo_get_scaled_font(cr);
  cairo_glyph_t* glyphs = nullptr;
  int count = 0;
  if (cairo_scaled_font_text_to_glyphs(font, x, y, s.c_str(), -1, &glyphs, &count, nullptr, nullptr, nullptr) !=
      CAIRO_STATUS_SUCCESS)
    return stroked_outline(cr, x, y, s);
  GlyphHalos& halos = halos_of(target);
  for (int i = 0; i < count; ++i)
    if (cairo_surface_t* form = halos.form(font, glyphs[i].index)) {
      cairo_set_source_surface(cr, form, glyphs[i].x, glyphs[i].y);
      cairo_paint(cr);
    }
  cairo_glyph_free(glyphs);
  cairo_new_path(cr);
  cairo_set_line_width(cr, kHaloWidth);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
}

}  // namespace kerf::exporters::typeset
