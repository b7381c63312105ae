// Text on a Cairo page in the plan report's look, shared by the report and the kerf diff
// plot so both set type the same way: colour, font, width, aligned text and haloed labels.
// It does NOT lay anything out or wrap lines; callers place each string.
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "exporters/palette.hpp"

namespace kerf::exporters::typeset {

using palette::Rgb;

// The one family both documents are set in.
inline constexpr const char* kFont = "DejaVu Sans";

enum class Align { Left, Centre, Right };  // of x against the string

void colour(cairo_t* cr, Rgb c, double alpha = 1.0);
void font(cairo_t* cr, double size_pt, bool bold = false);
double text_width(cairo_t* cr, const std::string& s);  // pt at the current font
// Draws s with its baseline at y; returns its width (pt).
double text(cairo_t* cr, double x, double y, const std::string& s, Rgb c, Align a = Align::Left);
// Text over the drawing, with a white halo so it reads over any line.
void label(cairo_t* cr, double x, double y, const std::string& s, Rgb c, Align a = Align::Left);

// Many strings in one font and colour drawn as one run of glyphs: what text() draws for each,
// in one Cairo call instead of a call (and a text object in a PDF) per string. Use: add() each
// string at the font it is to be set in (the current font when added), then show().
// The sheet's 190 pages of tables set 68 000 cells this way, a row to a run.
class GlyphRun {
 public:
  explicit GlyphRun(cairo_t* cr) : cr_(cr) {}
  void add(double x, double y, const std::string& s, Align a = Align::Left);
  void show(Rgb c);  // draws what was added and empties the run

 private:
  cairo_t* cr_;
  std::vector<cairo_glyph_t> glyphs_;
};

}  // namespace kerf::exporters::typeset
