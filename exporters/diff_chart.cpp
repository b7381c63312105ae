// The diff plot's drawing kit and its time charts (diff_chart.hpp).
#include "exporters/diff_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace kerf::exporters::plot {
namespace {

constexpr double kColumnPt = 0.5;     // a series keeps its extremes per half point of x
constexpr double kTitleSize = 8.5;
constexpr double kTickSize = 6.5;
constexpr double kAxisLeft = 34.0;    // room for the y tick labels
constexpr double kAxisBottom = 20.0;  // room for the x tick labels and unit
constexpr double kTitleHeight = 14.0;
constexpr int kTargetTicks = 5;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(hi >= lo); }
};

double tick_step(double span) { return nice_ceiling(span / kTargetTicks); }

std::string tick_text(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 0.5 * step * 1e-6 ? 0.0 : v);
  return buf;
}

// The series' points on the page, keeping each half point's lowest and highest in order.
std::vector<Pt> thinned(const std::vector<Pt>& pts, double x0, double sx, double y0, double sy) {
  std::vector<Pt> out;
  long column = std::numeric_limits<long>::min();
  Pt lo{}, hi{};
  size_t lo_i = 0, hi_i = 0;
  const auto flush = [&] {
    if (column == std::numeric_limits<long>::min()) return;
    if (lo_i <= hi_i) {
      out.push_back(lo);
      if (hi_i != lo_i) out.push_back(hi);
    } else {
      out.push_back(hi);
      out.push_back(lo);
    }
  };
  for (size_t i = 0; i < pts.size(); ++i) {
    const Pt q{x0 + sx * pts[i].x, y0 - sy * pts[i].y};
    const long c = static_cast<long>(std::floor(q.x / kColumnPt));
    if (c != column) {
      flush();
      column = c;
      lo = hi = q;
      lo_i = hi_i = i;
      continue;
    }
    if (q.y > lo.y) lo = q, lo_i = i;  // page y grows down: "lo" is the lowest on the page
    if (q.y < hi.y) hi = q, hi_i = i;
  }
  flush();
  return out;
}

void stroke_series(cairo_t* cr, const std::vector<Pt>& page, const Series& s) {
  if (page.size() < 2) return;
  cairo_move_to(cr, page[0].x, page[0].y);
  for (size_t i = 1; i < page.size(); ++i) cairo_line_to(cr, page[i].x, page[i].y);
  colour(cr, s.colour);
  cairo_set_line_width(cr, s.width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (s.dashed) {
    const double d[2] = {2.5, 1.5};
    cairo_set_dash(cr, d, 2, 0.0);
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

struct Axes {
  Rect plot;
  Range x, y;
  double sx = 1.0, sy = 1.0, x0 = 0.0, y0 = 0.0;
  Pt page(Pt p) const { return {x0 + sx * p.x, y0 - sy * p.y}; }
};

Axes axes_for(const Rect& area, const Chart& chart) {
  Axes a;
  a.plot = {area.x + kAxisLeft, area.y + kTitleHeight, area.w - kAxisLeft - 4.0, area.h - kTitleHeight - kAxisBottom};
  for (const Series& s : chart.series)
    for (const Pt& p : s.points) {
      a.x.add(p.x);
      a.y.add(p.y);
    }
  if (a.x.empty()) a.x = {0.0, 1.0};
  if (a.y.empty()) a.y = {-1.0, 1.0};
  if (chart.symmetric) {
    const double m = nice_ceiling(std::max({std::abs(a.y.lo), std::abs(a.y.hi), 1e-3}));
    a.y = {-m, m};
  } else {
    // 5 % of room above and below, so a line at the extreme stays off the frame.
    const double span = std::max(a.y.hi - a.y.lo, 1e-3), step = tick_step(span);
    a.y = {std::floor((a.y.lo - 0.05 * span) / step) * step, std::ceil((a.y.hi + 0.05 * span) / step) * step};
    if (a.y.hi - a.y.lo < step) a.y.hi = a.y.lo + step;
  }
  if (a.x.hi - a.x.lo < 1e-9) a.x.hi = a.x.lo + 1.0;
  a.sx = a.plot.w / (a.x.hi - a.x.lo);
  a.sy = a.plot.h / (a.y.hi - a.y.lo);
  a.x0 = a.plot.x - a.sx * a.x.lo;
  a.y0 = a.plot.y + a.plot.h + a.sy * a.y.lo;
  return a;
}

void draw_grid(cairo_t* cr, const Axes& a, const Chart& chart) {
  font(cr, kTickSize);
  cairo_set_line_width(cr, 0.4);
  const double ys = tick_step(a.y.hi - a.y.lo);
  for (double v = std::ceil(a.y.lo / ys) * ys; v <= a.y.hi + 1e-9 * ys; v += ys) {
    const double py = a.page({0.0, v}).y;
    colour(cr, std::abs(v) < 1e-9 * ys ? kGrey : kRule);
    cairo_move_to(cr, a.plot.x, py);
    cairo_line_to(cr, a.plot.x + a.plot.w, py);
    cairo_stroke(cr);
    text(cr, a.plot.x - 3.0, py + 2.3, tick_text(v, ys), kGrey, Align::Right);
  }
  const double xs = tick_step(a.x.hi - a.x.lo);
  for (double v = std::ceil(a.x.lo / xs) * xs; v <= a.x.hi + 1e-9 * xs; v += xs) {
    const double px = a.page({v, 0.0}).x;
    colour(cr, kRule);
    cairo_move_to(cr, px, a.plot.y);
    cairo_line_to(cr, px, a.plot.y + a.plot.h);
    cairo_stroke(cr);
    text(cr, px, a.plot.y + a.plot.h + 9.0, tick_text(v, xs), kGrey, Align::Centre);
  }
  text(cr, a.plot.x + a.plot.w, a.plot.y + a.plot.h + 17.5, chart.x_unit, kGrey, Align::Right);
  colour(cr, kGrey);
  cairo_set_line_width(cr, 0.6);
  cairo_rectangle(cr, a.plot.x, a.plot.y, a.plot.w, a.plot.h);
  cairo_stroke(cr);
}

// Under the x axis, left of its unit: the chart's title line stays free for the title.
void draw_legend(cairo_t* cr, const Axes& a, const Chart& chart) {
  font(cr, kTickSize);
  double x = a.plot.x;
  const double y = a.plot.y + a.plot.h + 17.5;
  for (const Series& s : chart.series) {
    if (s.name.empty()) continue;
    stroke_series(cr, {{x, y - 2.2}, {x + 13.0, y - 2.2}}, s);
    x += 16.0 + text(cr, x + 16.0, y, s.name, kBlack) + 10.0;
  }
}

void draw_events(cairo_t* cr, const Axes& a, const Chart& chart) {
  double last = -std::numeric_limits<double>::infinity();
  cairo_set_line_width(cr, 0.4);
  for (const ChartEvent& e : chart.events) {
    const double px = a.page({e.x, 0.0}).x;
    if (px < a.plot.x - kColumnPt || px > a.plot.x + a.plot.w + kColumnPt) continue;  // the last row is on the frame
    if (e.text.empty() && px - last < kColumnPt) continue;
    last = px;
    colour(cr, kRed, 0.5);
    cairo_move_to(cr, px, a.plot.y);
    cairo_line_to(cr, px, a.plot.y + a.plot.h);
    cairo_stroke(cr);
    if (e.text.empty()) continue;
    font(cr, kTickSize);
    label(cr, px - 2.0, a.plot.y + 8.0, e.text, kRed, Align::Right);
  }
}

void draw_marks(cairo_t* cr, const Axes& a, const Chart& chart) {
  for (const ChartMark& m : chart.marks) {
    const Pt p = a.page(m.at);
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.x, p.y, 2.2, 0.0, 2 * M_PI);
    colour(cr, kSpot);
    cairo_fill(cr);
    font(cr, kTickSize, true);
    label(cr, p.x + 3.0, p.y - 3.0, m.text, kSpot);
  }
}

}  // namespace

std::string fmt(const char* f, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

Rgb ramp(double f) {
  constexpr Rgb kStops[] = {kBlue, kGreen, kYellow, kRed};
  constexpr int kLast = 3;
  f = std::clamp(std::isfinite(f) ? f : 1.0, 0.0, 1.0) * kLast;
  const int i = std::min(kLast - 1, static_cast<int>(std::floor(f)));
  const double w = f - i;
  const Rgb a = kStops[i], b = kStops[i + 1];
  return {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b)};
}

double nice_ceiling(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v * (1.0 - 1e-12)) return m * p;
  return 10.0 * p;
}

double fine_ceiling(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
    if (m * p >= v * (1.0 - 1e-12)) return m * p;
  return 10.0 * p;
}

void draw_chart(cairo_t* cr, const Rect& area, const Chart& chart) {
  font(cr, kTitleSize, true);
  text(cr, area.x, area.y + 9.0, chart.title, kBlack);
  const Axes a = axes_for(area, chart);
  draw_grid(cr, a, chart);
  const bool any = std::any_of(chart.series.begin(), chart.series.end(), [](const Series& s) { return !s.points.empty(); });
  if (!any) {
    font(cr, kTickSize + 1.0);
    text(cr, a.plot.x + 0.5 * a.plot.w, a.plot.y + 0.5 * a.plot.h, chart.empty_note, kGrey, Align::Centre);
    return;
  }
  cairo_save(cr);
  cairo_rectangle(cr, a.plot.x, a.plot.y, a.plot.w, a.plot.h);
  cairo_clip(cr);
  draw_events(cr, a, chart);
  for (const Series& s : chart.series) stroke_series(cr, thinned(s.points, a.x0, a.sx, a.y0, a.sy), s);
  cairo_restore(cr);
  draw_marks(cr, a, chart);
  draw_legend(cr, a, chart);
}

}  // namespace kerf::exporters::plot
