// The root <svg>'s size: width, height, viewBox and preserveAspectRatio give s, the mm per user
// unit along x and y (the units rule in formats/svg_reader.cpp's header). It does NOT apply the
// viewBox origin or alignment (they move the page, not the parts), nor nested viewports.
// Private to the SVG reader.
#pragma once

#include <libxml/tree.h>

#include <string>
#include <vector>

namespace kerf::formats::svg {

// One px, the user unit without an absolute size.
constexpr double kMmPerPx = 25.4 / 96.0;

struct Frame {
  double sx = kMmPerPx, sy = kMmPerPx;  // mm per user unit along x and y
  std::string units;                    // for Drawing::units
  double viewport_w = 0, viewport_h = 0;  // user units, for percentage lengths
  std::vector<std::string> warnings;
};

// The frame of `root`, or InputError naming it for a bad width, height or viewBox.
Frame root_frame(const std::string& file, xmlNode* root);

}  // namespace kerf::formats::svg
