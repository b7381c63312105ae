// Internal to kerf_exporter_cairo: the white halo round a label's glyphs (cairo_text.hpp).
// On a PDF page each label's halo is drawn once per font and size, into a Form XObject that
// every later use of that label paints again: a glyph outline stroked as a path is written,
// compressed and parsed on every page otherwise (the sheet's 257-page report carried 5 MB of
// halo outlines), and a form per glyph cost a paint per glyph. Elsewhere (SVG, PNG) the halo
// is the string's outline stroked, as before.
#pragma once

#include <cairo.h>

#include <string>

namespace kerf::exporters::typeset {

inline constexpr double kHaloWidth = 2.4;  // pt: clears a hairline or a cut line beside small type

// Strokes the halo of s set with its origin at (x, y) at the current font; leaves the line
// width at kHaloWidth and the join round (as a stroked halo does), no current path.
void halo(cairo_t* cr, double x, double y, const std::string& s);

}  // namespace kerf::exporters::typeset
