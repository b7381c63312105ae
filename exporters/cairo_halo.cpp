// Glyph halos as reusable forms on PDF surfaces (cairo_halo.hpp).
#include "exporters/cairo_halo.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "exporters/palette.hpp"

namespace kerf::exporters::typeset {
namespace {

// One bounded recording surface per label string of a scaled font, holding the string's
// outline stroked white with its origin at (0, 0). Cairo's PDF surface writes a recording
// surface painted again (the same surface) as one Form XObject for the whole document; each
// paint costs Cairo a replay of the form when it analyses and writes the page, so a label is one
// paint, not one per glyph (the sheet's 200 part pages: 0.21 s of their 0.49 s of page output
// went to 19 000 glyph halos).
class LabelHalos {
 public:
  LabelHalos() = default;
  LabelHalos(const LabelHalos&) = delete;
  LabelHalos& operator=(const LabelHalos&) = delete;
  ~LabelHalos() {
    for (auto& [key, form] : forms_)
      if (form) cairo_surface_destroy(form);
    for (cairo_scaled_font_t* f : fonts_) cairo_scaled_font_destroy(f);
  }

  // The form of `s` in `font`, or null for a string without ink (spaces) or that Cairo cannot set.
  cairo_surface_t* form(cairo_scaled_font_t* font, const std::string& s) {
    auto key = std::make_pair(font, s);
    if (auto it = forms_.find(key); it != forms_.end()) return it->second;
    // The font is held, so that its address names the same font for the document's life.
    if (std::find(fonts_.begin(), fonts_.end(), font) == fonts_.end()) fonts_.push_back(cairo_scaled_font_reference(font));
    cairo_surface_t* made = draw(font, s);
    forms_.emplace(std::move(key), made);
    return made;
  }

 private:
  static cairo_surface_t* draw(cairo_scaled_font_t* font, const std::string& s) {
    cairo_glyph_t* glyphs = nullptr;
    int count = 0;
    if (cairo_scaled_font_text_to_glyphs(font, 0.0, 0.0, s.c_str(), -1, &glyphs, &count, nullptr, nullptr, nullptr) !=
        CAIRO_STATUS_SUCCESS)
      return nullptr;
    cairo_text_extents_t ink;
    cairo_scaled_font_glyph_extents(font, glyphs, count, &ink);
    cairo_surface_t* form = nullptr;
    if (ink.width > 0.0 && ink.height > 0.0) {
      const double pad = kHaloWidth;  // more than the half width and the round joins' reach
      cairo_rectangle_t box{std::floor(ink.x_bearing - pad), std::floor(ink.y_bearing - pad),
                            std::ceil(ink.width + 2 * pad) + 1.0, std::ceil(ink.height + 2 * pad) + 1.0};
      form = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &box);
      cairo_t* cr = cairo_create(form);
      cairo_set_scaled_font(cr, font);
      cairo_glyph_path(cr, glyphs, count);
      cairo_set_source_rgb(cr, palette::kWhite.r, palette::kWhite.g, palette::kWhite.b);
      cairo_set_line_width(cr, kHaloWidth);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      cairo_stroke(cr);
      cairo_destroy(cr);
    }
    cairo_glyph_free(glyphs);
    return form;
  }

  std::map<std::pair<cairo_scaled_font_t*, std::string>, cairo_surface_t*> forms_;
  std::vector<cairo_scaled_font_t*> fonts_;
};

const cairo_user_data_key_t kHalosKey{};

LabelHalos& halos_of(cairo_surface_t* surface) {
  if (void* h = cairo_surface_get_user_data(surface, &kHalosKey)) return *static_cast<LabelHalos*>(h);
  auto* h = new LabelHalos;
  cairo_surface_set_user_data(surface, &kHalosKey, h, [](void* p) { delete static_cast<LabelHalos*>(p); });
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
  if (cairo_surface_t* form = halos_of(target).form(cairo_get_scaled_font(cr), s)) {
    cairo_set_source_surface(cr, form, x, y);
    cairo_paint(cr);
  }
  cairo_new_path(cr);
  cairo_set_line_width(cr, kHaloWidth);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
}

}  // namespace kerf::exporters::typeset
