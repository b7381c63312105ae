// The legend of the side panel (report_panel.hpp).
#include <cmath>

#include "exporters/report_panel.hpp"

namespace kerf::exporters::detail {

double measured_legend_height(cairo_t* cr, double x, double w) {
  cairo_push_group(cr);
  Panel p(cr, x, 0.0, w);
  legend(p, cr);
  cairo_pattern_destroy(cairo_pop_group(cr));
  return p.y();
}

void legend(Panel& p, cairo_t* cr) {
  p.heading("Legend");
  auto band = [cr](Rgb c) {
    return [cr, c](double x, double y, double w, double h) {
      stroke_line(cr, {{x + 2, y + h / 2}, {x + w - 2, y + h / 2}}, c, kBandWidth);
    };
  };
  p.entry("Outside (O): on the closure; the blade follows the curve", band(kOutside));
  p.entry("Convex (C): on the closure, tighter than Rmin: straight cuts, turned in waste", band(kConvex));
  p.entry("Interior (I): inside the closure: cut in, then reverse out", band(kInterior));
  p.entry("Saw-tooth (S): inside, tighter than Rmin: branch in, reverse out", band(kSawTooth));
  p.entry("Dubins link between sections, through waste", [cr](double x, double y, double w, double h) {
    stroke_line(cr, {{x + 2, y + h / 2}, {x + w - 2, y + h / 2}}, kLinkEdge, kLinkWidth + 1.0);
    stroke_line(cr, {{x + 2, y + h / 2}, {x + w - 2, y + h / 2}}, kLink, kLinkWidth);
  });
  p.entry("Reverse move: backs out along its own kerf", [cr](double x, double y, double w, double h) {
    stroke_line(cr, {{x + 2, y + h / 2 + 2}, {x + w - 2, y + h / 2 + 2}}, kOutside, kRunWidth);
    dashes(cr, 3.0, 1.8);
    stroke_line(cr, {{x + w - 2, y + h / 2 - 1}, {x + 2, y + h / 2 - 1}}, kReverse, kReverseWidth, 1.0,
                CAIRO_LINE_CAP_BUTT);
    no_dashes(cr);
    arrowhead(cr, {x + w / 2, y + h / 2 - 1}, {-1.0, 0.0}, 4.5, kReverse);
  });
  p.entry("Blade path and cutting direction (colour of its section)", [cr](double x, double y, double w, double h) {
    stroke_line(cr, {{x + 2, y + h / 2}, {x + w - 2, y + h / 2}}, kSawTooth, kRunWidth);
    arrowhead(cr, {x + w / 2, y + h / 2}, {1.0, 0.0}, kArrowSize, kSawTooth);
  });
  p.entry("Unreachable: not cut; needs a pilot hole or a relief cut", [cr](double x, double y, double w, double h) {
    stroke_line(cr, {{x + 5, y + h / 2}, {x + w - 5, y + h / 2}}, kUnreachable, kUnreachableWidth, 0.55);
    stroke_line(cr, {{x + 2, y + h / 2}, {x + w - 2, y + h / 2}}, kTarget, 0.7);
  });
  p.entry("Pilot hole: hollow proposed, filled used by the plan", [cr](double x, double y, double w, double h) {
    const double cx = x + w / 2, cy = y + h / 2;
    cairo_new_sub_path(cr);
    cairo_arc(cr, cx, cy, 4.0, 0.0, 2 * M_PI);
    colour(cr, kWhite);
    cairo_fill_preserve(cr);
    colour(cr, kPilot);
    cairo_set_line_width(cr, 1.3);
    cairo_stroke(cr);
    stroke_line(cr, {{cx - 6.5, cy}, {cx + 6.5, cy}}, kPilot, 0.9);
    stroke_line(cr, {{cx, cy - 6.5}, {cx, cy + 6.5}}, kPilot, 0.9);
  });
  p.entry("Relief cut: a straight cut in from waste", [cr](double x, double y, double w, double h) {
    dashes(cr, 6.0, 3.0);
    stroke_line(cr, {{x + 2, y + h / 2}, {x + w - 2, y + h / 2}}, kRelief, 1.8, 1.0, CAIRO_LINE_CAP_BUTT);
    no_dashes(cr);
  });
  p.entry("Closure curve (closing by a 2·Rmin disc)", [cr](double x, double y, double w, double h) {
    dashes(cr, 5.0, 3.0);
    stroke_line(cr, {{x + 2, y + h / 2}, {x + w - 2, y + h / 2}}, kClosure, 0.8);
    no_dashes(cr);
  });
  p.entry("Start of the cut, first heading", [cr](double x, double y, double, double h) {
    const double cx = x + 7, cy = y + h / 2;
    ringed_disc(cr, cx, cy, 4.5, kBlack);
    cairo_arc(cr, cx, cy, 1.8, 0.0, 2 * M_PI);
    cairo_fill(cr);
    stroke_line(cr, {{cx + 6, cy}, {cx + 18, cy}}, kBlack, 1.4, 1.0, CAIRO_LINE_CAP_BUTT);
    arrowhead(cr, {cx + 19, cy}, {1.0, 0.0}, 6.0, kBlack);
  });
  p.entry("Cutting order of a section (1 = first)", [cr](double x, double y, double, double h) {
    const double cx = x + 12, cy = y + h / 2;
    ringed_disc(cr, cx, cy, 5.5, kConvex);
    font(cr, 6.5, true);
    text(cr, cx, cy + 2.3, "3", kBlack, Align::Centre);
  });
}

}  // namespace kerf::exporters::detail
