// The plan's colours (the paper's Fig. 1, 3 and 6), shared by the report (Cairo) and the
// viewer (HTML), so a section, link or unreachable stretch has one colour wherever it is drawn.
// Only the colours live here; line widths and sizes belong to each surface.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace kerf::exporters::palette {

struct Rgb {
  double r, g, b;  // 0..1 per channel
};

inline constexpr Rgb kBlack{0.0, 0.0, 0.0};
inline constexpr Rgb kWhite{1.0, 1.0, 1.0};
inline constexpr Rgb kOutside{0.05, 0.05, 0.05};
inline constexpr Rgb kConvex{0.13, 0.63, 0.22};
inline constexpr Rgb kInterior{0.93, 0.33, 0.63};
inline constexpr Rgb kSawTooth{0.12, 0.42, 0.90};
inline constexpr Rgb kLink{0.98, 0.80, 0.05};
inline constexpr Rgb kLinkEdge{0.62, 0.48, 0.0};
inline constexpr Rgb kReverse{0.84, 0.10, 0.12};
inline constexpr Rgb kUnreachable{1.0, 0.55, 0.08};
inline constexpr Rgb kUnreachableText{0.80, 0.30, 0.0};
inline constexpr Rgb kRelief{0.85, 0.33, 0.0};
inline constexpr Rgb kPilot{0.48, 0.16, 0.72};
inline constexpr Rgb kClosure{0.45, 0.45, 0.45};
inline constexpr Rgb kTarget{0.70, 0.70, 0.70};
inline constexpr Rgb kGrey{0.40, 0.40, 0.40};
inline constexpr Rgb kRule{0.80, 0.80, 0.80};

// A section type or path kind O C I S; anything else is a link.
constexpr Rgb type_colour(char t) {
  switch (t) {
    case 'O': return kOutside;
    case 'C': return kConvex;
    case 'I': return kInterior;
    case 'S': return kSawTooth;
    default: return kLink;
  }
}

// "#rrggbb", for CSS and SVG.
inline std::string css_hex(Rgb c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(255.0 * std::clamp(v, 0.0, 1.0))); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

}  // namespace kerf::exporters::palette
