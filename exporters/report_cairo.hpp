// Internal to kerf_exporter_report: drawing primitives in page units on a Cairo context:
// polylines mapped to the page, strokes, dashes, arrowheads, the ringed disc of marks, and
// text set in the report's look (exporters/cairo_text.hpp, shared with the diff plot).
#pragma once

#include <cairo.h>

#include <string>
#include <unordered_map>
#include <vector>

#include "exporters/cairo_text.hpp"
#include "exporters/report_page.hpp"

namespace kerf::exporters::detail {

using typeset::Align;  // exporters/cairo_text.hpp: the diff plot sets type the same way
using typeset::colour;
using typeset::GlyphRun;
using typeset::font;
using typeset::label;
using typeset::text;
using typeset::text_width;

// Drawing points to the page, dropping points closer than kMinStep; `closed` ends at the first.
Polyline to_page(const Polyline& pts, const Xform& t, bool closed);
void trace(cairo_t* cr, const Polyline& page);  // a path through the points
// The points of a page polyline that a line needs to pass within kFlatness of all of them,
// in order, both ends kept: a straight or gently curved stretch sampled at every trajectory
// row keeps a few, so Cairo writes, compresses and strokes far fewer. stroke_line strokes
// this; the ink grid and the arrows still follow every point, so nothing moves.
Polyline flatten(const Polyline& page);
double page_length(const Polyline& page);
// A white disc with a coloured ring: the start mark and the order numbers.
void ringed_disc(cairo_t* cr, double cx, double cy, double r, Rgb ring);
// The line through flatten(page).
void stroke_line(cairo_t* cr, const Polyline& page, Rgb c, double width, double alpha = 1.0,
                 cairo_line_cap_t cap = CAIRO_LINE_CAP_ROUND);
// stroke_line of only the stretches of flatten(page) that come near `keep`: a segment wholly
// outside it is left out and the line broken there (a translucent dashed line is stroked
// whole). A view
// clipped to a rect that lies inside `keep` by more than the line's half width looks the
// same, and Cairo writes only what shows (the sheet's part pages had 60 % of their points,
// the text's 78 %, off the view). An opaque dashed line is cut to `keep` itself, each
// stretch stroked with the dash offset the whole line has there, so its dashes stay put.
void stroke_line_within(cairo_t* cr, const Polyline& page, const Rect& keep, Rgb c, double width, double alpha = 1.0,
                        cairo_line_cap_t cap = CAIRO_LINE_CAP_ROUND);
void dashes(cairo_t* cr, double on, double off);
void no_dashes(cairo_t* cr);
// A copy of a page polyline moved sideways by d (left of travel, y down).
Polyline offset(const Polyline& page, double d);
void arrowhead(cairo_t* cr, Point tip_at, Point u, double size, Rgb c);
// Arrowheads along a page polyline: every `spacing` pt, and one in the middle of a short run.
// With `keep`, arrowheads whose point lies outside it are not drawn (the others stay put).
void arrows_along(cairo_t* cr, const Polyline& page, Rgb c, double size, double spacing, double min_len,
                  const Rect* keep = nullptr);
void frame_box(cairo_t* cr, const Rect& r, Rgb c, double width);
// Widths of words already measured, at one font face and size: a table's cells repeat their
// words (the sheet's 600 unreachable reasons share most of theirs).
using WordWidths = std::unordered_map<std::string, double>;
// Splits s into lines no wider than `width` at the current font. `widths`, when given, must
// have been filled at that font only.
std::vector<std::string> wrap(cairo_t* cr, const std::string& s, double width, WordWidths* widths = nullptr);

}  // namespace kerf::exporters::detail
