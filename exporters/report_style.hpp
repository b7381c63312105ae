// Internal to kerf_exporter_report: the report's look, in page units (pt): the paper's colours
// (Fig. 1, 3, 6, from exporters/palette.hpp, which the viewer shares), sizes of the page's
// areas and of every line and mark, and the words and numbers the report prints.
// Only values and text: nothing here draws.
#pragma once

#include <string>

#include "exporters/palette.hpp"
#include "exporters/report_draw.hpp"
#include "geometry/types.hpp"

namespace kerf::exporters::detail {

using geometry::BBox;
using geometry::Point;
using geometry::Polyline;

using Rgb = palette::Rgb;  // exporters/palette.hpp: the viewer uses the same colours
using palette::kBlack;
using palette::kWhite;
using palette::kOutside;
using palette::kConvex;
using palette::kInterior;
using palette::kSawTooth;
using palette::kLink;
using palette::kLinkEdge;
using palette::kReverse;
using palette::kUnreachable;
using palette::kUnreachableText;
using palette::kRelief;
using palette::kPilot;
using palette::kClosure;
using palette::kTarget;
using palette::kGrey;
using palette::kRule;

constexpr double kMargin = 28.0;
constexpr double kPanelWidth = 236.0;
constexpr double kMapTop = 70.0;
constexpr double kMapBottom = kPageHeight - 52.0;
constexpr double kMapPad = 18.0;  // room for marks around the drawing
constexpr double kInsetPad = 4.0;  // an inset's frame is context already

constexpr double kBandWidth = 2.8;    // section colour along the target curve
constexpr double kRunWidth = 1.0;     // the blade's path
constexpr double kLinkWidth = 2.0;
constexpr double kReverseWidth = 1.1;
constexpr double kReverseOffset = 2.6;  // reverse moves sit beside the kerf they retrace
constexpr double kUnreachableWidth = 10.0;
constexpr double kArrowSpacing = 95.0;
constexpr double kArrowSize = 5.5;
constexpr double kMinStep = 0.3;  // drop page points closer than this: size follows the page
// ... and points that a line through their neighbours passes within this of (pt: 18 µm on
// paper, 1/1440 in, a twelfth of the thinnest line, 0.6 pt). 0.01 pt kept gear's overview
// at 87 k points; 0.05 pt halves them (its report 0.11 s of CPU less, the PDF 639 -> 422 kB).
// ReportPage.FlatteningKeepsTheLineWithinItsTolerance.
constexpr double kFlatness = 0.05;

using palette::type_colour;

const char* type_name(char t);                   // "Outside", "Convex", ... for O C I S, else "Link"
std::string fmt(const char* f, double v);        // printf of one number
std::string length_text(double mm);              // "12.3 mm", "1.234 m"
std::string duration_text(double s);             // "1 h 02 min 03 s", "4 min 05 s", "6 s"
std::string basename_of(const std::string& path);

}  // namespace kerf::exporters::detail
