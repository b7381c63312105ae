// Internal to kerf_exporter_report: the drawing of a plan on one view of the page (the
// overview, a part's page, an inset). Use: MapPainter(cr, input, xform, grid, view).draw()
// with the view clipped; the grid holds the ink already there and gets the map's.
// report_map.cpp draws the curve, the sections, the links and the path; report_labels.cpp
// the marks and labels (pilot holes, start, order numbers, unreachable stretches, relief
// cuts), each placed where it hides least.
#pragma once

#include <cairo.h>

#include <optional>
#include <string>
#include <vector>

#include "exporters/loop_arc.hpp"
#include "exporters/report_cairo.hpp"
#include "exporters/report_ink.hpp"

namespace kerf::exporters::detail {

using LoopArc = loop_arc::ArcTable<Point>;

// Drawing boxes (mm) of the long polylines a map draws, made once per report: a view that
// shows only a part of the drawing (a part's page, a detail, an inset) skips what lies wholly
// off it instead of mapping, stroking and clipping every vertex of the plan on every page.
struct MapBounds {
  std::vector<BBox> loops, closure, runs;  // by index into ReportInput's lists
  std::vector<BBox> unreachable, relief;   // of each unreachable stretch and its relief cut
  std::vector<BBox> unreachable_loop;      // of all the stretches of each stretch's loop
};
MapBounds map_bounds(const ReportInput& in);

// Direction of the loop at arc length s, in page units (unit vector, y down).
Point page_tangent(const LoopArc& loop, double s, const Xform& t);

// Arc length a section spans on its loop of this perimeter (the whole loop for a full-loop
// section).
double section_span(const ReportSection& s, double perimeter);

// A scale bar at (x, y): the longest 1, 2 or 5 x 10^k mm that fits in `max_w` pt.
void scale_bar(cairo_t* cr, const Xform& t, double x, double y, double max_w, bool print_ratio);

class MapPainter {
 public:
  // With `bounds` (map_bounds(in)), what lies wholly off the view is not drawn at all;
  // without, everything is drawn and clipped. The view looks the same either way.
  MapPainter(cairo_t* cr, const ReportInput& in, const Xform& t, InkGrid& grid, Rect view,
             const MapBounds* bounds = nullptr)
      : cr_(cr), in_(in), t_(t), grid_(grid), view_(view), bounds_(bounds), arcs_(in.loops.size()) {}

  // Section colours go over the paths: on the curve a forward path is the band's own colour
  // anyway, reverse moves sit beside it, and however busy the cutting, the type of every
  // stretch of the curve stays readable. Direction arrows and marks go on top.
  void draw();

  // Labels keep clear of this box too (an inset drawn over the map later).
  void keep_out(const Rect& r) { taken_.push_back(r); }
  // Records every label placed, and every one left out, into `p` (may be null).
  void record_into(ReportPlacement* p) { record_ = p; }

 private:
  // Marks of things off this view are not drawn (their lines are clipped anyway).
  bool visible(Point p) const { return p.x >= view_.x && p.y >= view_.y && p.x <= view_.x + view_.w && p.y <= view_.y + view_.h; }

  const Polyline* loop_points(int loop) const {
    if (loop < 0 || static_cast<size_t>(loop) >= in_.loops.size()) return nullptr;
    const Polyline& p = in_.loops[static_cast<size_t>(loop)].points;
    return p.size() >= 2 ? &p : nullptr;
  }
  // The arc-length table of a loop that loop_points() gives, built on first use: sections
  // and badges look up many places on one loop, each in O(log n).
  const LoopArc& arc(int loop) {
    std::optional<LoopArc>& a = arcs_[static_cast<size_t>(loop)];
    if (!a) a.emplace(in_.loops[static_cast<size_t>(loop)].points);
    return *a;
  }

  // Whether item i of one of MapBounds' lists comes near this view (always without bounds).
  bool may_show(std::vector<BBox> MapBounds::*list, size_t i) const;
  bool near_view(const BBox& b) const;  // a drawing box within kCullMargin of the view
  // Whether every point of drawing box b maps off the view (an empty box does too).
  bool misses_view(const BBox& b) const;

  void line(const Polyline& page, Rgb c, double width, double alpha = 1.0, cairo_line_cap_t cap = CAIRO_LINE_CAP_ROUND);
  // A label whose box is w x h around centre `at`: drawn with a halo, and its box taken.
  void place_label(Point at, const std::string& s, Rgb c, double size);
  // Of candidate centres, the one hiding least ink whose w x h box lies inside the view and
  // covers no label placed so far; none when every one is blocked (then counted as dropped).
  std::optional<Point> free_spot(const std::vector<Point>& candidates, double w, double h);
  // A label's or badge's box, taken: no later label may cover it.
  void take(const Rect& r);
  // Candidates around a box, nearest first: below, above, right, left, then further out.
  std::vector<Point> around_box(const BBox& b, double w, double h) const;

  // report_map.cpp: the curve, sections, links and path.
  void unreachable_bands();
  void closure();
  void target();
  void section_bands();
  void path_lines();
  void direction_arrows();
  void relief_cuts();

  // report_labels.cpp: marks and labels.
  void relief_labels();
  void pilot_mark(Point p, bool filled, size_t count);
  void pilot_leads();  // dotted leads from each proposed pilot hole to the stretch it serves
  void pilot_holes();
  void start_mark();
  void order_badges();
  void unreachable_labels();

  cairo_t* cr_;
  const ReportInput& in_;
  Xform t_;
  InkGrid& grid_;
  Rect view_;
  const MapBounds* bounds_;
  std::vector<Rect> taken_;  // labels and badges placed, and keep-out boxes
  ReportPlacement* record_ = nullptr;
  std::vector<std::optional<LoopArc>> arcs_;  // by loop index, see arc()
};

}  // namespace kerf::exporters::detail
