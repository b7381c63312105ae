// Internal to kerf_exporter_report: where things go on the page. A drawing maps to the page
// by a scale and an offset only (Xform); Rect is a box in pt, y down. Also the overview's
// map area and the extent of everything a report draws.
#pragma once

#include "exporters/report_style.hpp"

namespace kerf::exporters::detail {

struct Xform {
  double scale = 1.0, x0 = 0.0, y0 = 0.0;
  Point operator()(Point p) const { return {x0 + scale * p.x, y0 - scale * p.y}; }
};

struct Rect {
  double x, y, w, h;
};

// The drawing box `world` (mm) fitted into `area` (pt) with `pad` pt to spare, centred.
Xform fit(const BBox& world, const Rect& area, double pad = kMapPad);

// The overview's map, left of the side panel.
Rect map_area();

void add_points(BBox& b, const Polyline& pts);

// Loops, closure, runs, unreachable stretches, relief cuts and pilot holes: what is drawn.
BBox everything(const ReportInput& in);

// A drawing box on the page.
Rect page_rect(const BBox& b, const Xform& t);

// The w x h box centred on c.
inline Rect around(Point c, double w, double h) { return {c.x - 0.5 * w, c.y - 0.5 * h, w, h}; }

}  // namespace kerf::exporters::detail
