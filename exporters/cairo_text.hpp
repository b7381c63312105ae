// Text on a Cairo page in the plan report's look, shared by the report and the kerf diff
// plot so both set type the same way: colour, font, width, aligned text and haloed labels.
// It does NOT lay anything out or wrap lines; callers place each string.
#pragma once

#include <cairo.h>

#include <string>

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

}  // namespace kerf::exporters::typeset
