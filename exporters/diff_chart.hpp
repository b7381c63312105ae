// Internal to kerf_exporter_diff: the small drawing kit of the diff plot (page transform,
// text, the error colour ramp) and a time chart with axes, ticks, legend and series thinned
// to the page (the extremes of every half point are kept, so a one-row spike still shows).
// The colours, font and sizes are the plan report's (exporters/report_draw.cpp).
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "exporters/cairo_text.hpp"

namespace kerf::exporters::plot {

// A4 landscape in pt, as the plan report.
inline constexpr double kPageWidth = 841.89;
inline constexpr double kPageHeight = 595.28;

using Rgb = palette::Rgb;
// The report's palette.
using palette::kBlack;
using palette::kWhite;
using palette::kTarget;  // the planned path, as the report's target curve
using palette::kGrey;
using palette::kRule;
inline constexpr Rgb kBlue{0.12, 0.42, 0.90};
inline constexpr Rgb kGreen{0.13, 0.63, 0.22};
inline constexpr Rgb kYellow{0.98, 0.75, 0.05};
inline constexpr Rgb kRed{0.84, 0.10, 0.12};
inline constexpr Rgb kPurple{0.48, 0.16, 0.72};
inline constexpr Rgb kPink{0.93, 0.33, 0.63};
inline constexpr Rgb kSpot{0.62, 0.0, 0.52};  // worst spots: apart from every colour of the error ramp

struct Rect {
  double x, y, w, h;
};

struct Pt {
  double x = 0.0, y = 0.0;
};

// Text and colour as the plan report sets them (exporters/cairo_text.hpp).
using typeset::Align;
using typeset::colour;
using typeset::font;
using typeset::label;
using typeset::text;
using typeset::text_width;
std::string fmt(const char* f, double v);

// The error ramp: blue (0) through green and yellow to red (1), clamped.
Rgb ramp(double f);

// 1, 2 or 5 x 10^k at or above v (v > 0).
double nice_ceiling(double v);
// The same with finer steps (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8 x 10^k): a colour scale's end.
double fine_ceiling(double v);

struct Series {
  std::vector<Pt> points;  // data units, x increasing
  Rgb colour;
  double width = 0.8;
  bool dashed = false;
  std::string name;        // in the legend; empty for none
};

// A numbered mark at a data point (the worst spots on the error chart).
struct ChartMark {
  Pt at;
  std::string text;
};

// A moment marked across the chart (a failed solve, the stop that ended the run).
struct ChartEvent {
  double x = 0.0;
  std::string text;  // drawn at the top; empty for a bare line
};

struct Chart {
  std::string title;   // with the y unit, e.g. "Cross-track error (mm)"
  std::string x_unit;
  std::vector<Series> series;
  std::vector<ChartMark> marks;
  std::vector<ChartEvent> events;  // in x order; lines closer than half a point are drawn once
  bool symmetric = false;  // y range symmetric about 0
  std::string empty_note;  // said instead when no series has points
};

void draw_chart(cairo_t* cr, const Rect& area, const Chart& chart);

}  // namespace kerf::exporters::plot
