// Internal to kerf_exporter_report: details, the small busy places of a plan (unreachable
// stretches, saw-tooth sections) that the overview shows too small to read. Use:
// find_details() on the overview's transform; inset_spot() for an empty place on the map;
// draw_inset() there, or detail_marker() alone where no inset fits (the PDF gives each detail
// a page as well).
#pragma once

#include <cairo.h>

#include <optional>
#include <string>
#include <vector>

#include "exporters/report_ink.hpp"

namespace kerf::exporters::detail {

struct Detail {
  BBox frame;        // drawing mm
  std::string name;  // "A", "B", ...
  std::string why;   // for the page title
};

// At most six, the most unreachable first, merged where they sit within 20 pt of each other.
std::vector<Detail> find_details(const ReportInput& in, const Xform& t);

// The largest empty place on the map for an inset, if any: corners first, then anywhere
// (inside a part is fine: a framed inset reads as an inset), nearest the detail it shows.
std::optional<Rect> inset_spot(const ReportInput& in, const Xform& t, const Rect& area, const BBox& frame);

// The detail's place on the overview: a box with its letter.
void detail_marker(cairo_t* cr, const Detail& d, const Xform& t);

// The inset in `box` with a connector to its marker on the overview; `bounds` as MapPainter
// takes them (report_map.hpp).
struct MapBounds;
void draw_inset(cairo_t* cr, const ReportInput& in, const Detail& d, const Rect& box, const Xform& overview,
                const MapBounds* bounds = nullptr);

}  // namespace kerf::exporters::detail
