// The curve, the sections, the links and the blade's path on one view (report_map.hpp).
#include "exporters/report_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace kerf::exporters::detail {
namespace {

// How far off the view (pt) a line, a segment of a line or an arrowhead may lie and still
// be drawn: more than any line's half width, an arrowhead or the reverse moves' offset, and
// more than the ink grid's reach (a mark_line disc of 2 cells of 3 pt round a point one cell
// off the grid). Pinned by ReportCull.PartPageDrawsTheSameAsDrawingEverything (tests/report).
constexpr double kCullMargin = 24.0;

Rect grown(const Rect& r, double d) { return {r.x - d, r.y - d, r.w + 2 * d, r.h + 2 * d}; }

bool overlap(const Rect& a, const Rect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

BBox box_of(const Polyline& pts) {
  BBox b;
  add_points(b, pts);
  return b;
}

}  // namespace

MapBounds map_bounds(const ReportInput& in) {
  MapBounds m;
  for (const auto& l : in.loops) m.loops.push_back(box_of(l.points));
  for (const auto& c : in.closure) m.closure.push_back(box_of(c));
  for (const auto& r : in.runs) m.runs.push_back(box_of(r.points));
  std::map<int, BBox> of_loop;
  for (const auto& u : in.unreachable) {
    m.unreachable.push_back(box_of(u.points));
    m.relief.push_back(box_of(u.relief_cut));
    if (!m.unreachable.back().empty()) of_loop[u.loop].add(m.unreachable.back());
  }
  for (const auto& u : in.unreachable) m.unreachable_loop.push_back(of_loop[u.loop]);
  return m;
}

Point page_tangent(const LoopArc& loop, double s, const Xform& t) {
  const double ds = std::max(0.5 / t.scale, 1e-6);
  const Point a = t(loop.point_at(s - ds)), b = t(loop.point_at(s + ds));
  const double d = geometry::distance(a, b);
  return d > 0.0 ? (b - a) * (1.0 / d) : Point{1.0, 0.0};
}

double section_span(const ReportSection& s, double per) {
  if (per <= 0.0) return 0.0;
  double span = std::fmod(s.s1 - s.s0, per);
  if (span < 0.0) span += per;
  if (span <= 1e-9 * per) span = s.length > 0.5 * per ? per : 0.0;
  return span;
}

void MapPainter::draw() {
  unreachable_bands();
  closure();
  target();
  path_lines();
  relief_cuts();
  pilot_leads();
  section_bands();
  direction_arrows();
  pilot_holes();
  start_mark();
  order_badges();
  unreachable_labels();
  relief_labels();
}

bool MapPainter::may_show(std::vector<BBox> MapBounds::*list, size_t i) const {
  return !bounds_ || near_view((bounds_->*list)[i]);
}

bool MapPainter::near_view(const BBox& b) const {
  return !b.empty() && overlap(page_rect(b, t_), grown(view_, kCullMargin));
}

bool MapPainter::misses_view(const BBox& b) const {
  if (b.empty()) return true;
  // The corners' images bound every point's image: the map is a scale and a shift.
  BBox page;
  page.add(t_(Point{b.xmin, b.ymin}));
  page.add(t_(Point{b.xmax, b.ymax}));
  return page.xmax < view_.x || page.xmin > view_.x + view_.w || page.ymax < view_.y || page.ymin > view_.y + view_.h;
}

void MapPainter::line(const Polyline& page, Rgb c, double width, double alpha, cairo_line_cap_t cap) {
  if (bounds_) stroke_line_within(cr_, page, grown(view_, kCullMargin), c, width, alpha, cap);
  else stroke_line(cr_, page, c, width, alpha, cap);
  grid_.mark_line(page, width);
}

void MapPainter::place_label(Point at, const std::string& s, Rgb c, double size) {
  font(cr_, size, true);
  label(cr_, at.x, at.y + 0.35 * size, s, c, Align::Centre);
  const Rect box = around(at, text_width(cr_, s) + 2.0, size + 2.0);
  grid_.mark_rect(box);
  take(box);
}

namespace {

bool inside(const Rect& outer, const Rect& r) {
  return r.x >= outer.x && r.y >= outer.y && r.x + r.w <= outer.x + outer.w && r.y + r.h <= outer.y + outer.h;
}

}  // namespace

std::optional<Point> MapPainter::free_spot(const std::vector<Point>& candidates, double w, double h) {
  std::vector<Point> free;
  for (const Point& c : candidates) {
    const Rect box = around(c, w, h);
    if (inside(view_, box) &&
        std::none_of(taken_.begin(), taken_.end(), [&](const Rect& t) { return overlap(t, box); }))
      free.push_back(c);
  }
  if (free.empty()) {
    if (record_) ++record_->dropped;
    return std::nullopt;
  }
  return best_spot(grid_, free, w, h);
}

void MapPainter::take(const Rect& r) {
  taken_.push_back(r);
  if (record_) record_->labels.push_back({r.x, r.y, r.w, r.h});
}

std::vector<Point> MapPainter::around_box(const BBox& b, double w, double h) const {
  std::vector<Point> c;
  const Point mid{0.5 * (b.xmin + b.xmax), 0.5 * (b.ymin + b.ymax)};
  for (double d : {4.0, 12.0, 24.0, 40.0}) {
    c.push_back({mid.x, b.ymax + d + 0.5 * h});
    c.push_back({mid.x, b.ymin - d - 0.5 * h});
    c.push_back({b.xmax + d + 0.5 * w, mid.y});
    c.push_back({b.xmin - d - 0.5 * w, mid.y});
    c.push_back({b.xmax + d + 0.5 * w, b.ymax + d + 0.5 * h});
    c.push_back({b.xmin - d - 0.5 * w, b.ymin - d - 0.5 * h});
  }
  return c;
}

void MapPainter::unreachable_bands() {
  for (size_t i = 0; i < in_.unreachable.size(); ++i) {
    if (!may_show(&MapBounds::unreachable, i)) continue;
    Polyline page = to_page(in_.unreachable[i].points, t_, false);
    if (page.size() == 1) page.push_back(page.front());
    // The band is under everything: it takes no room from labels.
    if (bounds_) stroke_line_within(cr_, page, grown(view_, kCullMargin), kUnreachable, kUnreachableWidth, 0.55);
    else stroke_line(cr_, page, kUnreachable, kUnreachableWidth, 0.55);
  }
}

void MapPainter::closure() {
  dashes(cr_, 5.0, 3.0);
  for (size_t i = 0; i < in_.closure.size(); ++i)
    if (may_show(&MapBounds::closure, i)) line(to_page(in_.closure[i], t_, true), kClosure, 0.8);
  no_dashes(cr_);
}

void MapPainter::target() {
  for (size_t i = 0; i < in_.loops.size(); ++i)
    if (may_show(&MapBounds::loops, i)) line(to_page(in_.loops[i].points, t_, true), kTarget, 0.7);
}

void MapPainter::section_bands() {
  // Long types first, so short C and S stretches stay visible on top.
  for (char type : {'O', 'I', 'C', 'S'})
    for (const auto& s : in_.sections) {
      if (s.type != type) continue;
      if (!loop_points(s.loop) || !may_show(&MapBounds::loops, static_cast<size_t>(s.loop))) continue;
      Polyline page = to_page(arc(s.loop).stretch(s.s0, s.s1, s.length), t_, false);
      if (page.size() == 1) page.push_back(page.front());
      line(page, type_colour(s.type), kBandWidth);
    }
}

void MapPainter::path_lines() {
  // Forward cuts, then links, then reverse moves on top (they retrace earlier kerf).
  const auto& runs = in_.runs;
  for (size_t i = 0; i < runs.size(); ++i)
    if (runs[i].direction > 0 && runs[i].kind != 'L' && may_show(&MapBounds::runs, i))
      line(to_page(runs[i].points, t_, false), type_colour(runs[i].kind), kRunWidth);
  for (size_t i = 0; i < runs.size(); ++i)
    if (runs[i].direction > 0 && runs[i].kind == 'L' && may_show(&MapBounds::runs, i)) {
      const Polyline page = to_page(runs[i].points, t_, false);
      line(page, kLinkEdge, kLinkWidth + 1.0);
      line(page, kLink, kLinkWidth);
    }
  dashes(cr_, 3.0, 1.8);
  for (size_t i = 0; i < runs.size(); ++i)
    if (runs[i].direction < 0 && may_show(&MapBounds::runs, i))
      line(offset(to_page(runs[i].points, t_, false), kReverseOffset), kReverse, kReverseWidth, 1.0,
           CAIRO_LINE_CAP_BUTT);
  no_dashes(cr_);
}

void MapPainter::direction_arrows() {
  const auto& runs = in_.runs;
  const Rect keep = grown(view_, kCullMargin);
  const Rect* off_view = bounds_ ? &keep : nullptr;  // arrowheads off the view are left out
  for (size_t i = 0; i < runs.size(); ++i)
    if (runs[i].direction > 0 && may_show(&MapBounds::runs, i))
      arrows_along(cr_, to_page(runs[i].points, t_, false), runs[i].kind == 'L' ? kLinkEdge : type_colour(runs[i].kind),
                   kArrowSize, kArrowSpacing, 24.0, off_view);
  for (size_t i = 0; i < runs.size(); ++i)
    if (runs[i].direction < 0 && may_show(&MapBounds::runs, i))
      arrows_along(cr_, offset(to_page(runs[i].points, t_, false), kReverseOffset), kReverse, 4.5, kArrowSpacing, 24.0,
                   off_view);
}

void MapPainter::relief_cuts() {
  dashes(cr_, 6.0, 3.0);
  for (size_t i = 0; i < in_.unreachable.size(); ++i)
    if (may_show(&MapBounds::relief, i))
      line(to_page(in_.unreachable[i].relief_cut, t_, false), kRelief, 1.8, 1.0, CAIRO_LINE_CAP_BUTT);
  no_dashes(cr_);
}

void scale_bar(cairo_t* cr, const Xform& t, double x, double y, double max_w, bool print_ratio) {
  const double want = max_w / t.scale;
  double len = std::pow(10.0, std::floor(std::log10(want)));
  if (5.0 * len <= want) len *= 5.0;
  else if (2.0 * len <= want) len *= 2.0;
  const double w = len * t.scale;
  for (int i = 0; i < 4; ++i) {
    cairo_rectangle(cr, x + i * w / 4, y, w / 4, 4.0);
    colour(cr, i % 2 == 0 ? kBlack : kWhite);
    cairo_fill_preserve(cr);
    colour(cr, kBlack);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
  }
  font(cr, 7.5);
  text(cr, x, y + 13.0, "0", kBlack, Align::Centre);
  const std::string end = len >= 1000.0 ? fmt("%g m", len / 1000.0) : fmt("%g mm", len);
  text(cr, x + w, y + 13.0, end, kBlack, Align::Centre);
  if (!print_ratio) return;
  // What one drawing mm is on paper, when the PDF is printed at 100 %.
  const double ratio = 1.0 / (t.scale * 25.4 / 72.0);
  font(cr, 6.5);
  const std::string r = ratio >= 10.0 ? "1:" + fmt("%.0f", ratio)
                        : ratio >= 1.0  ? "1:" + fmt("%.2g", ratio)
                                        : fmt("%.3g", 1.0 / ratio) + ":1";  // an enlargement
  text(cr, x + w + 22.0, y + 5.0, "scale " + r + " when printed on A4 at 100 %", kGrey);
}

}  // namespace kerf::exporters::detail
