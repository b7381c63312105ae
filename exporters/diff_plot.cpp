// The diff plot's page (diff_plot.hpp): one drawing function per page element, painted onto
// an SVG, PDF or PNG surface. Every size is in page units (pt), so any plan reads the same.
#include "exporters/diff_plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "exporters/cairo_canvas.hpp"
#include "exporters/diff_chart.hpp"
#include "formats/atomic_file.hpp"

namespace kerf::exporters {
namespace {

using namespace plot;

constexpr double kMargin = 28.0;
constexpr Rect kMap{kMargin, 58.0, 440.0, 480.0};
constexpr double kPanelX = 490.0;
constexpr double kPanelW = kPageWidth - kMargin - kPanelX;
constexpr double kFiguresTop = 62.0;
constexpr double kChartsBottom = 566.0;
constexpr double kChartGap = 14.0;
constexpr double kMapPad = 30.0;      // room for the worst-spot marks around the paths
constexpr double kMinStep = 0.3;      // thin page polylines to this step: size follows the page
// ... and to no more steps than this per path: a 14-hour run goes round its sheet many
// times, and the page shows the last pass on top anyway, so the file stays a few MB.
constexpr double kMaxPathSteps = 12000.0;
constexpr int kColourBins = 32;       // the actual path changes colour in this many steps
constexpr double kPlanWidth = 0.9;
constexpr double kActualWidth = 1.5;
constexpr double kLineHeight = 10.0;  // the figures block
constexpr double kFigureSize = 7.3;
constexpr double kSpotRing = 6.0;     // worst-spot discs, pt
constexpr double kSpotLead = 15.0;    // how far a disc sits from its spot
constexpr double kDegPerRad = 180.0 / M_PI;
// Text sizes (pt), as the plan report's: title, subtitle, marks, scales.
constexpr double kTitleText = 14.0;
constexpr double kSubtitleText = 8.0;
constexpr double kMarkText = 7.0;
constexpr double kScaleText = 6.5;
// Line widths (pt): frames, series, and reference series (dashed) under them.
constexpr double kHairline = 0.5;
constexpr double kSeriesWidth = 0.7;
constexpr double kReferenceWidth = 0.6;

struct Xform {
  double scale = 1.0, x0 = 0.0, y0 = 0.0;
  Pt operator()(double x, double y) const { return {x0 + scale * x, y0 - scale * y}; }
};

struct Box {
  double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY;
  void add(double x, double y) {
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  }
};

Xform fit(const Box& b, const Rect& area) {
  const double w = std::max(b.xmax - b.xmin, 1e-3), h = std::max(b.ymax - b.ymin, 1e-3);
  Xform t;
  t.scale = std::min((area.w - 2 * kMapPad) / w, (area.h - 2 * kMapPad) / h);
  t.x0 = area.x + 0.5 * area.w - t.scale * 0.5 * (b.xmin + b.xmax);
  t.y0 = area.y + 0.5 * area.h + t.scale * 0.5 * (b.ymin + b.ymax);
  return t;
}

double dist(Pt a, Pt b) { return std::hypot(a.x - b.x, a.y - b.y); }

Xform map_transform(const DiffPlotInput& in) {
  Box b;
  for (const auto& r : in.plan.rows()) b.add(r.x, r.y);
  for (const auto& m : in.result.matches) b.add(in.log.rows[m.log_row].x, in.log.rows[m.log_row].y);
  return fit(b, kMap);
}

void stroke(cairo_t* cr, const std::vector<Pt>& page, Rgb c, double width) {
  if (page.size() < 2) return;
  cairo_move_to(cr, page[0].x, page[0].y);
  for (size_t i = 1; i < page.size(); ++i) cairo_line_to(cr, page[i].x, page[i].y);
  colour(cr, c);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

// The thinning step for a path of this page length, pt.
double step_for(double page_length) { return std::max(kMinStep, page_length / kMaxPathSteps); }

// The planned path, thin grey, as the report draws the target curve.
void draw_plan(cairo_t* cr, const diff::PlanPath& plan, const Xform& t) {
  const double step = step_for(plan.length() * t.scale);
  std::vector<Pt> page;
  for (const auto& r : plan.rows()) {
    const Pt q = t(r.x, r.y);
    if (page.empty() || dist(q, page.back()) >= step) page.push_back(q);
  }
  const auto& last = plan.rows().back();
  page.push_back(t(last.x, last.y));
  stroke(cr, page, kTarget, kPlanWidth);
}

int colour_bin(double e, double scale) {
  return std::clamp(static_cast<int>(std::floor(e / scale * kColourBins)), 0, kColourBins - 1);
}

// The logged path coloured by |cross-track|: a new stroke where the colour changes; each
// page step takes the largest error of the rows it thins away, so peaks keep their colour.
void draw_actual(cairo_t* cr, const DiffPlotInput& in, const Xform& t, double scale) {
  const auto& matches = in.result.matches;
  double length = 0.0;
  for (size_t i = 1; i < matches.size(); ++i) {
    const auto& a = in.log.rows[matches[i - 1].log_row];
    const auto& b = in.log.rows[matches[i].log_row];
    length += std::hypot(b.x - a.x, b.y - a.y);
  }
  const double step = step_for(length * t.scale);
  std::vector<Pt> piece;
  int bin = -1;
  double pending = 0.0;
  size_t last_row = 0;
  const auto flush = [&] {
    stroke(cr, piece, ramp((bin + 0.5) / kColourBins), kActualWidth);
    piece.clear();
  };
  for (const diff::Match& m : matches) {
    const auto& row = in.log.rows[m.log_row];
    const Pt q = t(row.x, row.y);
    if (!piece.empty() && m.log_row > last_row + 1) {  // rows without a pose: a gap
      flush();
      bin = -1;
    }
    last_row = m.log_row;
    pending = std::max(pending, std::abs(m.cross_track));
    if (!piece.empty() && dist(q, piece.back()) < step) continue;
    const int b = colour_bin(pending, scale);
    pending = 0.0;
    if (b != bin && !piece.empty()) {
      const Pt joint = piece.back();
      flush();
      piece.push_back(joint);
    }
    bin = b;
    piece.push_back(q);
  }
  flush();
}

void colour_bar(cairo_t* cr, double scale) {
  const double x = kMap.x + kMap.w - 190.0, y = kMap.y + kMap.h + 8.0, w = 150.0, h = 6.0;
  constexpr int kSteps = 60;
  for (int i = 0; i < kSteps; ++i) {
    cairo_rectangle(cr, x + w * i / kSteps, y, w / kSteps + 0.2, h);
    colour(cr, ramp((i + 0.5) / kSteps));
    cairo_fill(cr);
  }
  colour(cr, kGrey);
  cairo_set_line_width(cr, kHairline);
  cairo_rectangle(cr, x, y, w, h);
  cairo_stroke(cr);
  font(cr, kScaleText);
  for (int i = 0; i <= 4; ++i) {
    const double v = scale * i / 4;
    text(cr, x + w * i / 4, y + h + 8.0, fmt(scale >= 10.0 ? "%.0f" : scale >= 1.0 ? "%.1f" : "%.2f", v), kGrey,
         Align::Centre);
  }
  text(cr, x + w + 6.0, y + h, "mm", kGrey);
  text(cr, x - 6.0, y + h, "|cross-track|", kBlack, Align::Right);
}

void scale_bar(cairo_t* cr, const Xform& t) {
  const double want = 80.0 / t.scale;  // about 80 pt of drawing
  const double len = nice_ceiling(want) > 1.5 * want ? nice_ceiling(want) / 2.0 : nice_ceiling(want);
  const double x = kMap.x + 4.0, y = kMap.y + kMap.h + 9.0, w = len * t.scale;
  colour(cr, kBlack);
  cairo_set_line_width(cr, 0.8);
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x, y + 4.0);
  cairo_line_to(cr, x + w, y + 4.0);
  cairo_line_to(cr, x + w, y);
  cairo_stroke(cr);
  font(cr, kScaleText);
  text(cr, x + w + 5.0, y + 5.0, len >= 1000.0 ? fmt("%g m", len / 1000.0) : fmt("%g mm", len), kBlack);
}

// Worst spots: a cross on the logged pose and a numbered disc beside it, pushed away from
// the map's centre so it does not hide the paths.
void draw_worst(cairo_t* cr, const DiffPlotInput& in, const Xform& t) {
  const Pt centre{kMap.x + 0.5 * kMap.w, kMap.y + 0.5 * kMap.h};
  for (size_t i = 0; i < in.result.worst.size(); ++i) {
    const diff::WorstSpot& w = in.result.worst[i];
    const Pt p = t(w.x, w.y), q = t(w.px, w.py);
    stroke(cr, {p, q}, kSpot, 0.8);
    double ux = p.x - centre.x, uy = p.y - centre.y;
    const double n = std::hypot(ux, uy);
    ux = n > 1e-9 ? ux / n : 0.0;
    uy = n > 1e-9 ? uy / n : -1.0;
    const Pt d{p.x + kSpotLead * ux, p.y + kSpotLead * uy};
    stroke(cr, {p, {d.x - kSpotRing * ux, d.y - kSpotRing * uy}}, kSpot, 0.6);
    cairo_new_sub_path(cr);
    cairo_arc(cr, d.x, d.y, kSpotRing, 0.0, 2 * M_PI);
    colour(cr, kWhite);
    cairo_fill_preserve(cr);
    colour(cr, kSpot);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
    font(cr, kMarkText, true);
    text(cr, d.x, d.y + 2.5, std::to_string(i + 1), kSpot, Align::Centre);
    // The size beside a disc above or below its spot, under one left or right of it, so it
    // stays inside the map.
    font(cr, kScaleText);
    const std::string size = fmt("%.1f mm", std::abs(w.cross_track));
    if (std::abs(ux) > std::abs(uy))
      label(cr, d.x, d.y + kSpotRing + 8.0, size, kSpot, Align::Centre);
    else
      label(cr, d.x + kSpotRing + 2.5, d.y + 2.3, size, kSpot);
  }
}

// Where a kerf-run log's run was stopped by a fault: a red square on its last pose, named.
void draw_stop(cairo_t* cr, const DiffPlotInput& in, const Xform& t) {
  if (in.log.kind != diff::LogKind::Run || in.result.matches.empty()) return;
  const auto& last = in.log.rows[in.result.matches.back().log_row];
  const auto& final_row = in.log.rows.back();
  if (!diff::is_stop(final_row.status) || final_row.status == diff::RunStatus::Done) return;
  constexpr double kSquare = 5.0;  // pt
  const Pt p = t(last.x, last.y);
  cairo_rectangle(cr, p.x - 0.5 * kSquare, p.y - 0.5 * kSquare, kSquare, kSquare);
  colour(cr, kRed);
  cairo_fill(cr);
  font(cr, kMarkText, true);
  label(cr, p.x + kSquare, p.y - kSquare, std::string("stopped: ") + diff::status_name(final_row.status), kRed);
}

std::string base_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

void header(cairo_t* cr, const DiffPlotInput& in) {
  font(cr, kTitleText, true);
  text(cr, kMargin, 30.0, "kerf diff", kBlack);
  font(cr, kSubtitleText);
  const std::string kind = in.source.log_kind == diff::LogKind::Run ? "kerf-run log" : "kerf-sim truth log";
  const double subtitle_end =
      kMargin + text(cr, kMargin, 44.0,
                     base_name(in.source.log_file) + " (" + kind + ") against the plan " + base_name(in.source.plan_file),
                     kGrey);
  font(cr, kMarkText);
  const std::string legend = "grey: planned path    colour: logged path";
  // Beside the subtitle when both fit, else on the title's line (long file names).
  constexpr double kGap = 12.0;  // pt
  const bool fits = subtitle_end + kGap <= kMap.x + kMap.w - text_width(cr, legend);
  text(cr, kMap.x + kMap.w, fits ? 44.0 : 30.0, legend, kGrey, Align::Right);
}

std::string figures_line(const diff::ErrorFigures& f, double k, const char* number, const char* unit) {
  if (f.rows == 0) return "no rows";
  return std::string("max ") + fmt(number, f.max * k) + "   rms " + fmt(number, f.rms * k) + "   p95 " +
         fmt(number, f.p95 * k) + " " + unit;
}

class Lines {
 public:
  explicit Lines(cairo_t* cr) : cr_(cr) {}
  void add(const std::string& name, const std::string& value, Rgb c = kBlack) {
    font(cr_, kFigureSize, true);
    text(cr_, kPanelX, y_, name, c);
    font(cr_, kFigureSize);
    text(cr_, kPanelX + 62.0, y_, value, c);
    y_ += kLineHeight;
  }
  void gap() { y_ += 0.4 * kLineHeight; }
  double bottom() const { return y_ - kLineHeight; }

 private:
  cairo_t* cr_;
  double y_ = kFiguresTop;
};

std::string kinds_line(const diff::DiffResult& r) {
  std::string s;
  for (const auto& k : r.kinds)
    s += std::string(s.empty() ? "" : "   ") + k.kind + " " + fmt("%.2f", k.errors.cross_track.max) + " / " +
         fmt("%.2f", k.errors.cross_track.rms);
  return s + " mm";
}

std::string direction_name(int dir) { return dir > 0 ? "forward" : dir < 0 ? "reverse" : "stopped"; }

void run_lines(Lines& lines, const diff::RunFigures& run) {
  std::string statuses;
  for (size_t i = 0; i < diff::kRunStatusCount; ++i)
    if (run.statuses[i] > 0)
      statuses += std::string(statuses.empty() ? "" : ", ") + diff::status_name(static_cast<diff::RunStatus>(i)) + " " +
                  std::to_string(run.statuses[i]);
  lines.add("Statuses", statuses);
  for (const auto& s : run.stops)
    lines.add("Stopped", s.reason + (s.message.empty() ? "" : ": " + s.message), s.reason == "done" ? kBlack : kRed);
  if (run.solves > 0)
    lines.add("Solve time", "p50 " + fmt("%.2f", run.solve_p50_ms) + " ms   p99 " + fmt("%.2f", run.solve_p99_ms) +
                                " ms   (" + std::to_string(run.solves) + " solves)");
}

// Returns the block's bottom, in pt.
double figures_block(cairo_t* cr, const DiffPlotInput& in) {
  const diff::DiffResult& r = in.result;
  Lines lines(cr);
  lines.add("Cross-track", figures_line(r.overall.cross_track, 1.0, "%.2f", "mm"));
  lines.add("Lag", figures_line(r.overall.along_track, 1.0, "%.2f", "s"));
  lines.add("Heading", figures_line(r.overall.heading, kDegPerRad, "%.2f", "deg"));
  if (r.radial)
    lines.add("Radial", figures_line(r.radial->error, 1.0, "%.2f", "mm") + fmt("   (r %.1f mm)", r.radial->circle.radius));
  lines.add("By kind", kinds_line(r) + "  (max / rms)");
  lines.add("Coverage", fmt("%.1f %%", 100.0 * r.coverage.fraction) + " of " + fmt("%.0f mm", r.coverage.planned_mm) +
                            " within " + fmt("%g mm", r.coverage.tolerance_mm) + ";  reached " +
                            fmt("%.1f %%", r.coverage.planned_mm > 0 ? 100.0 * r.coverage.reached_mm / r.coverage.planned_mm : 0.0));
  lines.add("Time", "run " + fmt("%.1f s", r.time.run_s) + ", plan " + fmt("%.1f s", r.time.plan_s) +
                        (r.time.arrived ? "" : "  (did not reach the end)"));
  if (r.run) run_lines(lines, *r.run);
  lines.gap();
  for (size_t i = 0; i < r.worst.size(); ++i) {
    const diff::WorstSpot& w = r.worst[i];
    lines.add(i == 0 ? "Worst spots" : "",
              std::to_string(i + 1) + "   " + fmt("%+.2f mm", w.cross_track) + " at " + fmt("%.1f s", w.t) +
                  ", " + (w.section >= 0 ? "section " + std::to_string(w.section) : std::string("link")) + " (" + w.kind +
                  ", " + direction_name(w.dir) + ")",
              kSpot);
  }
  return lines.bottom();
}

// From a kerf-run log, why things went as they did: every failed solve, and the stop that
// ended the run unless it was `done`, named.
std::vector<ChartEvent> run_events(const diff::Log& log) {
  std::vector<ChartEvent> events;
  if (log.kind != diff::LogKind::Run) return events;
  for (const auto& row : log.rows) {
    if (row.status == diff::RunStatus::SolveFailed) events.push_back({row.t, ""});
    if (diff::is_stop(row.status) && row.status != diff::RunStatus::Done)
      events.push_back({row.t, diff::status_name(row.status)});
  }
  return events;
}

// Cross-track error against time; for a plan that is one circle, the radial error instead
// (the paper's figure 5A). The worst spots are marked where they are in time.
Chart error_chart(const DiffPlotInput& in) {
  const auto& radial = in.result.radial;
  // Built whole: assigning short literals member by member trips GCC 12's -Wrestrict.
  Chart c{radial ? "Radial error against time (mm, outside the circle +)"
                 : "Cross-track error against time (mm, left of the plan +)",
          "time (s)", {}, {}, {}, true, ""};
  const auto error_of = [&](const diff::Match& m) {
    if (!radial) return m.cross_track;
    const auto& row = in.log.rows[m.log_row];
    return std::hypot(row.x - radial->circle.cx, row.y - radial->circle.cy) - radial->circle.radius;
  };
  Series e{{}, radial ? kPurple : kGrey, kSeriesWidth, false, ""};
  for (const auto& m : in.result.matches) e.points.push_back({in.log.rows[m.log_row].t, error_of(m)});
  c.series.push_back(std::move(e));
  for (size_t i = 0; i < in.result.worst.size(); ++i) {
    const diff::WorstSpot& w = in.result.worst[i];
    c.marks.push_back({{w.t, error_of(in.result.matches[w.match])}, std::to_string(i + 1)});
  }
  c.events = run_events(in.log);
  return c;
}

// Feed-forward against commanded (run log, paper figure 7C) or commanded against actual
// (truth log) wheel speeds.
Chart wheel_chart(const DiffPlotInput& in) {
  const bool run = in.source.log_kind == diff::LogKind::Run;
  Chart c{run ? "Wheel speeds: feed-forward against commanded (mm/s)" : "Wheel speeds: commanded against actual (mm/s)",
          "time (s)", {}, {}, {}, false, "no wheel speeds in this log"};
  Series lref{{}, kBlue, kReferenceWidth, true, run ? "left ff" : "left cmd"};
  Series l{{}, kBlue, kSeriesWidth, false, run ? "left cmd" : "left"};
  Series rref{{}, kPink, kReferenceWidth, true, run ? "right ff" : "right cmd"};
  Series r{{}, kPink, kSeriesWidth, false, run ? "right cmd" : "right"};
  for (const auto& row : in.log.rows) {
    const double t = row.t;
    const double a = run ? row.ul_ff : row.ul_cmd, b = run ? row.ul_cmd : row.ul_actual;
    const double e = run ? row.ur_ff : row.ur_cmd, f = run ? row.ur_cmd : row.ur_actual;
    if (std::isfinite(a)) lref.points.push_back({t, a});
    if (std::isfinite(b)) l.points.push_back({t, b});
    if (std::isfinite(e)) rref.points.push_back({t, e});
    if (std::isfinite(f)) r.points.push_back({t, f});
  }
  c.series = {std::move(lref), std::move(l), std::move(rref), std::move(r)};
  return c;
}

void draw_page(cairo_t* cr, const DiffPlotInput& in) {
  colour(cr, kWhite);
  cairo_paint(cr);
  header(cr, in);
  const Xform t = map_transform(in);
  const double scale = diff_error_scale(in.result.overall.cross_track.max);
  cairo_save(cr);
  cairo_rectangle(cr, kMap.x, kMap.y, kMap.w, kMap.h);
  cairo_clip(cr);
  draw_plan(cr, in.plan, t);
  draw_actual(cr, in, t, scale);
  cairo_restore(cr);
  draw_worst(cr, in, t);
  draw_stop(cr, in, t);
  colour(cr, kRule);
  cairo_set_line_width(cr, kHairline);
  cairo_rectangle(cr, kMap.x, kMap.y, kMap.w, kMap.h);
  cairo_stroke(cr);
  colour_bar(cr, scale);
  scale_bar(cr, t);
  // The two charts share what the figures leave of the panel.
  const double top = figures_block(cr, in) + kChartGap;
  const double h = 0.5 * (kChartsBottom - top - kChartGap);
  draw_chart(cr, {kPanelX, top, kPanelW, h}, error_chart(in));
  draw_chart(cr, {kPanelX, top + h + kChartGap, kPanelW, h}, wheel_chart(in));
}

constexpr const char* kWho = "diff plot";  // prefixes Cairo's errors

}  // namespace

std::optional<DiffPlotFormat> diff_plot_format(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "svg") return DiffPlotFormat::Svg;
  if (ext == "pdf") return DiffPlotFormat::Pdf;
  if (ext == "png") return DiffPlotFormat::Png;
  return std::nullopt;
}

std::string render_diff_plot(const DiffPlotInput& input, DiffPlotFormat format) {
  const auto draw = [&input](canvas::Canvas& c) { draw_page(c.cr(), input); };
  switch (format) {
    case DiffPlotFormat::Png: {
      const int w = static_cast<int>(std::lround(kPageWidth * kDiffPngPixelsPerPoint));
      const int h = static_cast<int>(std::lround(kPageHeight * kDiffPngPixelsPerPoint));
      return canvas::png_bytes(w, h, kDiffPngPixelsPerPoint, kWho, draw);
    }
    case DiffPlotFormat::Svg: return canvas::svg_bytes(kPageWidth, kPageHeight, kWho, draw);
    case DiffPlotFormat::Pdf: break;
  }
  return canvas::pdf_bytes(kPageWidth, kPageHeight, "kerf diff: " + input.source.log_file, kWho, draw);
}

void write_diff_plot(const std::string& path, const DiffPlotInput& input) {
  const auto format = diff_plot_format(path);
  if (!format) throw std::invalid_argument(path + ": the plot is .svg, .pdf or .png");
  formats::write_file_atomically(path, render_diff_plot(input, *format));
}

PlotColour diff_error_colour(double mm, double scale_mm) {
  const Rgb c = ramp((colour_bin(mm, scale_mm) + 0.5) / kColourBins);
  return {static_cast<int>(std::lround(255 * c.r)), static_cast<int>(std::lround(255 * c.g)),
          static_cast<int>(std::lround(255 * c.b))};
}

PlotArea diff_map_area() { return {kMap.x, kMap.y, kMap.w, kMap.h}; }

double diff_error_scale(double peak_mm) {
  constexpr double kSmallestScaleMm = 0.01;  // below the logs' printed resolution
  return fine_ceiling(std::max(peak_mm, kSmallestScaleMm));
}

}  // namespace kerf::exporters
