// Where things go on the page (report_page.hpp).
#include "exporters/report_page.hpp"

#include <algorithm>

namespace kerf::exporters::detail {

Xform fit(const BBox& world, const Rect& area, double pad) {
  BBox b = world;
  if (b.empty()) b = BBox{-50.0, -50.0, 50.0, 50.0};
  // A drawing with no extent in one direction still needs a finite scale.
  const double span = std::max({b.width(), b.height(), 1e-6});
  const double bw = std::max(b.width(), 1e-3 * span), bh = std::max(b.height(), 1e-3 * span);
  const double aw = area.w - 2 * pad, ah = area.h - 2 * pad;
  Xform t;
  t.scale = std::min(aw / bw, ah / bh);
  const double cx = 0.5 * (b.xmin + b.xmax), cy = 0.5 * (b.ymin + b.ymax);
  t.x0 = area.x + 0.5 * area.w - t.scale * cx;
  t.y0 = area.y + 0.5 * area.h + t.scale * cy;
  return t;
}

Rect map_area() { return {kMargin, kMapTop, kPageWidth - 2 * kMargin - kPanelWidth - 14.0, kMapBottom - kMapTop}; }

void add_points(BBox& b, const Polyline& pts) {
  for (const Point& p : pts) b.add(p);
}

BBox everything(const ReportInput& in) {
  BBox b;
  for (const auto& l : in.loops) add_points(b, l.points);
  for (const auto& c : in.closure) add_points(b, c);
  for (const auto& r : in.runs) add_points(b, r.points);
  for (const auto& u : in.unreachable) {
    add_points(b, u.points);
    add_points(b, u.relief_cut);
    if (u.pilot_hole) b.add(*u.pilot_hole);
  }
  for (const auto& p : in.pilot_holes) b.add(p.at);
  return b;
}

Rect page_rect(const BBox& b, const Xform& t) {
  const Point a = t(Point{b.xmin, b.ymax}), c = t(Point{b.xmax, b.ymin});
  return {a.x, a.y, c.x - a.x, c.y - a.y};
}

}  // namespace kerf::exporters::detail
