// The SVG reader's text helpers: numbers and points as messages write them, and attribute
// values trimmed, lower-cased or clipped. Private to the SVG reader (formats/svg_reader.cpp and
// formats/svg/); no XML here (element.hpp).
#pragma once

#include <cstddef>
#include <string>

#include "geometry/types.hpp"

namespace kerf::formats::svg {

// Six significant digits in the C locale, whatever the process locale is.
std::string fmt(double v);
// "(x, y)".
std::string fmt(geometry::Point p);

// Without leading and trailing white space.
std::string trim(std::string s);
std::string lower(std::string s);

// An attribute value quoted in a message: its first n characters, then "...".
std::string clip(const std::string& s, size_t n = 60);

}  // namespace kerf::formats::svg
