// The plan report's drawing, onto any Cairo context (docs/report.md). Everything is placed in
// page units (pt): a drawing is only mapped to the page by a scale and an offset, and every
// line width, mark and text size is fixed in pt, so a 10 mm part and a 10 m part are equally
// legible.
#include "exporters/report_draw.hpp"

#include "exporters/cairo_text.hpp"
#include "exporters/palette.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace kerf::exporters::detail {
namespace {

using geometry::BBox;
using geometry::Point;
using geometry::Polyline;

// ---- style: the paper's colours (Fig. 1, 3, 6) and page-unit sizes ----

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

using palette::type_colour;

const char* type_name(char t) {
  switch (t) {
    case 'O': return "Outside";
    case 'C': return "Convex";
    case 'I': return "Interior";
    case 'S': return "Saw-tooth";
    default: return "Link";
  }
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string length_text(double mm) {
  if (std::abs(mm) >= 1000.0) return fmt("%.3f m", mm / 1000.0);
  return fmt("%.1f mm", mm);
}

std::string duration_text(double s) {
  const long total = std::lround(std::max(0.0, s));
  char buf[64];
  if (total >= 3600)
    std::snprintf(buf, sizeof buf, "%ld h %02ld min %02ld s", total / 3600, (total / 60) % 60, total % 60);
  else if (total >= 60)
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", total / 60, total % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld s", total);
  return buf;
}

std::string basename_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// ---- page transform ----

struct Xform {
  double scale = 1.0, x0 = 0.0, y0 = 0.0;
  Point operator()(Point p) const { return {x0 + scale * p.x, y0 - scale * p.y}; }
};

struct Rect {
  double x, y, w, h;
};

Xform fit(const BBox& world, const Rect& area, double pad = kMapPad) {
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

// ---- Cairo helpers ----

using typeset::Align;  // exporters/cairo_text.hpp: the diff plot sets type the same way
using typeset::colour;
using typeset::font;
using typeset::label;
using typeset::text;
using typeset::text_width;

Polyline to_page(const Polyline& pts, const Xform& t, bool closed) {
  Polyline out;
  out.reserve(pts.size() + 1);
  for (const Point& p : pts) {
    const Point q = t(p);
    if (out.empty() || geometry::distance(q, out.back()) >= kMinStep) out.push_back(q);
  }
  if (!pts.empty()) {
    const Point last = t(closed ? pts.front() : pts.back());
    if (out.size() < 2 || out.back() != last) out.push_back(last);
  }
  return out;
}

void trace(cairo_t* cr, const Polyline& page) {
  if (page.empty()) return;
  cairo_move_to(cr, page[0].x, page[0].y);
  for (size_t i = 1; i < page.size(); ++i) cairo_line_to(cr, page[i].x, page[i].y);
}

double page_length(const Polyline& page) {
  double len = 0.0;
  for (size_t i = 1; i < page.size(); ++i) len += geometry::distance(page[i - 1], page[i]);
  return len;
}

// A white disc with a coloured ring: the start mark and the order numbers.
void ringed_disc(cairo_t* cr, double cx, double cy, double r, Rgb ring) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, cx, cy, r, 0.0, 2 * M_PI);
  colour(cr, kWhite);
  cairo_fill_preserve(cr);
  colour(cr, ring);
  cairo_set_line_width(cr, 1.3);
  cairo_stroke(cr);
}

void stroke_line(cairo_t* cr, const Polyline& page, Rgb c, double width, double alpha = 1.0,
                 cairo_line_cap_t cap = CAIRO_LINE_CAP_ROUND) {
  if (page.size() < 2) return;
  trace(cr, page);
  colour(cr, c, alpha);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, cap);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

void dashes(cairo_t* cr, double on, double off) {
  const double d[2] = {on, off};
  cairo_set_dash(cr, d, 2, 0.0);
}
void no_dashes(cairo_t* cr) { cairo_set_dash(cr, nullptr, 0, 0.0); }

// A copy of a page polyline moved sideways by d (left of travel, y down).
Polyline offset(const Polyline& page, double d) {
  Polyline out;
  const size_t n = page.size();
  for (size_t i = 0; i < n; ++i) {
    Point u{0.0, 0.0};
    if (i > 0) u = u + (page[i] - page[i - 1]) * (1.0 / std::max(1e-9, geometry::distance(page[i], page[i - 1])));
    if (i + 1 < n) u = u + (page[i + 1] - page[i]) * (1.0 / std::max(1e-9, geometry::distance(page[i + 1], page[i])));
    const double len = geometry::norm(u);
    if (len < 1e-9) {
      out.push_back(page[i]);
      continue;
    }
    u = u * (1.0 / len);
    out.push_back(page[i] + Point{u.y, -u.x} * d);
  }
  return out;
}

void arrowhead(cairo_t* cr, Point tip_at, Point u, double size, Rgb c) {
  const Point n{-u.y, u.x};
  const Point tip = tip_at + u * (0.5 * size);
  const Point back = tip_at - u * (0.5 * size);
  cairo_move_to(cr, tip.x, tip.y);
  cairo_line_to(cr, back.x + n.x * 0.45 * size, back.y + n.y * 0.45 * size);
  cairo_line_to(cr, back.x - n.x * 0.45 * size, back.y - n.y * 0.45 * size);
  cairo_close_path(cr);
  colour(cr, c);
  cairo_fill(cr);
}

// Arrowheads along a page polyline: every `spacing` pt, and one in the middle of a short run.
void arrows_along(cairo_t* cr, const Polyline& page, Rgb c, double size, double spacing, double min_len) {
  const double len = page_length(page);
  if (len < min_len) return;
  const int count = std::max(1, static_cast<int>(std::floor(len / spacing)));
  const double step = len / count;
  double target = 0.5 * step, acc = 0.0;
  for (size_t i = 1; i < page.size() && target < len; ++i) {
    const double d = geometry::distance(page[i - 1], page[i]);
    while (d > 0.0 && acc + d >= target && target < len) {
      const Point u = (page[i] - page[i - 1]) * (1.0 / d);
      arrowhead(cr, page[i - 1] + u * (target - acc), u, size, c);
      target += step;
    }
    acc += d;
  }
}

// ---- text ----

// Splits s into lines no wider than `width` at the current font.
std::vector<std::string> wrap(cairo_t* cr, const std::string& s, double width) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(cr, candidate) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    word.clear();
  };
  for (char ch : s) {
    if (ch == ' ') flush_word();
    else word += ch;
  }
  flush_word();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// ---- the map ----

// Which parts of the page already carry ink, in 3 pt cells, so that labels and badges go
// where they hide nothing. Cells outside `bounds` count as taken.
class InkGrid {
 public:
  explicit InkGrid(Rect bounds) : b_(bounds) {
    // Whole cells only: a label may not hang over the map's edge.
    nx_ = std::max(1, static_cast<int>(std::floor(b_.w / kCell)));
    ny_ = std::max(1, static_cast<int>(std::floor(b_.h / kCell)));
    v_.assign(static_cast<size_t>(nx_ * ny_), 0);
  }

  void mark_line(const Polyline& page, double width) {
    const int r = static_cast<int>(std::ceil(0.5 * width / kCell - 0.5));
    for (size_t i = 0; i < page.size(); ++i) {
      const Point a = page[i], b = i + 1 < page.size() ? page[i + 1] : page[i];
      const double d = geometry::distance(a, b);
      const int steps = std::max(1, static_cast<int>(std::ceil(d / (0.5 * kCell))));
      for (int k = 0; k <= steps; ++k) mark_disc(a + (b - a) * (static_cast<double>(k) / steps), r);
    }
  }
  void mark_rect(const Rect& r) {
    for (int j = cy(r.y); j <= cy(r.y + r.h); ++j)
      for (int i = cx(r.x); i <= cx(r.x + r.w); ++i) set(i, j);
  }
  // Taken cells under r; cells off the grid count 40 times: labels stay on the map.
  int cost(const Rect& r) const {
    const int i0 = cx(r.x), i1 = cx(r.x + r.w), j0 = cy(r.y), j1 = cy(r.y + r.h);
    if (!sum_.empty() && inside(i0, j0) && inside(i1, j1)) return sum(i1 + 1, j1 + 1) - sum(i0, j1 + 1) - sum(i1 + 1, j0) + sum(i0, j0);
    int n = 0;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) n += taken(i, j) ? (inside(i, j) ? 1 : 40) : 0;
    return n;
  }
  // Summed-area table for many queries over a grid that no longer changes.
  void freeze() {
    sum_.assign(static_cast<size_t>((nx_ + 1) * (ny_ + 1)), 0);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        sum_[idx(i + 1, j + 1)] = v_[static_cast<size_t>(j * nx_ + i)] + sum(i, j + 1) + sum(i + 1, j) - sum(i, j);
  }

 private:
  static constexpr double kCell = 3.0;
  int cx(double x) const { return static_cast<int>(std::floor((x - b_.x) / kCell)); }
  int cy(double y) const { return static_cast<int>(std::floor((y - b_.y) / kCell)); }
  size_t idx(int i, int j) const { return static_cast<size_t>(j * (nx_ + 1) + i); }
  int sum(int i, int j) const { return sum_[idx(i, j)]; }
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx_ && j < ny_; }
  bool taken(int i, int j) const { return !inside(i, j) || v_[static_cast<size_t>(j * nx_ + i)] != 0; }
  void set(int i, int j) {
    if (inside(i, j)) v_[static_cast<size_t>(j * nx_ + i)] = 1;
  }
  void mark_disc(Point p, int r) {
    const int i0 = cx(p.x), j0 = cy(p.y);
    for (int j = j0 - r; j <= j0 + r; ++j)
      for (int i = i0 - r; i <= i0 + r; ++i) set(i, j);
  }

  Rect b_;
  int nx_ = 0, ny_ = 0;
  std::vector<unsigned char> v_;
  std::vector<int> sum_;
};

Rect around(Point c, double w, double h) { return {c.x - 0.5 * w, c.y - 0.5 * h, w, h}; }

// Of candidate centres (in order of preference), the one whose w x h box hides least ink.
Point best_spot(const InkGrid& grid, const std::vector<Point>& candidates, double w, double h) {
  Point best = candidates.front();
  double best_cost = 1e300;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const double c = grid.cost(around(candidates[i], w, h)) * 10.0 + static_cast<double>(i);
    if (c < best_cost) {
      best_cost = c;
      best = candidates[i];
    }
  }
  return best;
}

// Direction of the loop at arc length s, in page units (unit vector, y down).
Point page_tangent(const Polyline& loop, double s, const Xform& t) {
  const double ds = std::max(0.5 / t.scale, 1e-6);
  const Point a = t(point_at(loop, s - ds)), b = t(point_at(loop, s + ds));
  const double d = geometry::distance(a, b);
  return d > 0.0 ? (b - a) * (1.0 / d) : Point{1.0, 0.0};
}

double section_span(const ReportSection& s, const Polyline& loop) {
  double per = 0.0;
  for (size_t i = 0; i < loop.size(); ++i) per += geometry::distance(loop[i], loop[(i + 1) % loop.size()]);
  if (per <= 0.0) return 0.0;
  double span = std::fmod(s.s1 - s.s0, per);
  if (span < 0.0) span += per;
  if (span <= 1e-9 * per) span = s.length > 0.5 * per ? per : 0.0;
  return span;
}

// Points closer than `gap` on the page share one mark.
template <typename T, typename Pos>
std::vector<std::vector<const T*>> cluster(const std::vector<T>& items, Pos pos, double gap) {
  std::vector<std::vector<const T*>> groups;
  std::vector<Point> centre;
  for (const T& it : items) {
    const std::optional<Point> p = pos(it);
    if (!p) continue;
    size_t k = 0;
    while (k < groups.size() && geometry::distance(centre[k], *p) > gap) ++k;
    if (k == groups.size()) {
      groups.emplace_back();
      centre.push_back(*p);
    }
    groups[k].push_back(&it);
  }
  return groups;
}

class MapPainter {
 public:
  MapPainter(cairo_t* cr, const ReportInput& in, const Xform& t, InkGrid& grid, Rect view)
      : cr_(cr), in_(in), t_(t), grid_(grid), view_(view) {}

  // Section colours go over the paths: on the curve a forward path is the band's own colour
  // anyway, reverse moves sit beside it, and however busy the cutting, the type of every
  // stretch of the curve stays readable. Direction arrows and marks go on top.
  void draw() {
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

 private:
  // Marks of things off this view are not drawn (their lines are clipped anyway).
  bool visible(Point p) const { return p.x >= view_.x && p.y >= view_.y && p.x <= view_.x + view_.w && p.y <= view_.y + view_.h; }

  const Polyline* loop_points(int loop) const {
    if (loop < 0 || static_cast<size_t>(loop) >= in_.loops.size()) return nullptr;
    const Polyline& p = in_.loops[static_cast<size_t>(loop)].points;
    return p.size() >= 2 ? &p : nullptr;
  }

  void line(const Polyline& page, Rgb c, double width, double alpha = 1.0, cairo_line_cap_t cap = CAIRO_LINE_CAP_ROUND) {
    stroke_line(cr_, page, c, width, alpha, cap);
    grid_.mark_line(page, width);
  }

  // A label whose box is w x h around centre `at`: drawn with a halo, and its box taken.
  void place_label(Point at, const std::string& s, Rgb c, double size) {
    font(cr_, size, true);
    label(cr_, at.x, at.y + 0.35 * size, s, c, Align::Centre);
    grid_.mark_rect(around(at, text_width(cr_, s) + 2.0, size + 2.0));
  }

  // Candidates around a box, nearest first: below, above, right, left, then further out.
  std::vector<Point> around_box(const BBox& b, double w, double h) const {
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

  void unreachable_bands() {
    for (const auto& u : in_.unreachable) {
      Polyline page = to_page(u.points, t_, false);
      if (page.size() == 1) page.push_back(page.front());
      // The band is under everything: it takes no room from labels.
      stroke_line(cr_, page, kUnreachable, kUnreachableWidth, 0.55);
    }
  }

  void closure() {
    dashes(cr_, 5.0, 3.0);
    for (const auto& c : in_.closure) line(to_page(c, t_, true), kClosure, 0.8);
    no_dashes(cr_);
  }

  void target() {
    for (const auto& l : in_.loops) line(to_page(l.points, t_, true), kTarget, 0.7);
  }

  void section_bands() {
    // Long types first, so short C and S stretches stay visible on top.
    for (char type : {'O', 'I', 'C', 'S'})
      for (const auto& s : in_.sections) {
        if (s.type != type) continue;
        const Polyline* loop = loop_points(s.loop);
        if (!loop) continue;
        Polyline page = to_page(stretch(*loop, s.s0, s.s1, s.length), t_, false);
        if (page.size() == 1) page.push_back(page.front());
        line(page, type_colour(s.type), kBandWidth);
      }
  }

  void path_lines() {
    // Forward cuts, then links, then reverse moves on top (they retrace earlier kerf).
    for (const auto& r : in_.runs)
      if (r.direction > 0 && r.kind != 'L') line(to_page(r.points, t_, false), type_colour(r.kind), kRunWidth);
    for (const auto& r : in_.runs)
      if (r.direction > 0 && r.kind == 'L') {
        const Polyline page = to_page(r.points, t_, false);
        line(page, kLinkEdge, kLinkWidth + 1.0);
        line(page, kLink, kLinkWidth);
      }
    dashes(cr_, 3.0, 1.8);
    for (const auto& r : in_.runs)
      if (r.direction < 0)
        line(offset(to_page(r.points, t_, false), kReverseOffset), kReverse, kReverseWidth, 1.0, CAIRO_LINE_CAP_BUTT);
    no_dashes(cr_);
  }

  void direction_arrows() {
    for (const auto& r : in_.runs)
      if (r.direction > 0)
        arrows_along(cr_, to_page(r.points, t_, false), r.kind == 'L' ? kLinkEdge : type_colour(r.kind), kArrowSize,
                     kArrowSpacing, 24.0);
    for (const auto& r : in_.runs)
      if (r.direction < 0)
        arrows_along(cr_, offset(to_page(r.points, t_, false), kReverseOffset), kReverse, 4.5, kArrowSpacing, 24.0);
  }

  void relief_cuts() {
    dashes(cr_, 6.0, 3.0);
    for (const auto& u : in_.unreachable) line(to_page(u.relief_cut, t_, false), kRelief, 1.8, 1.0, CAIRO_LINE_CAP_BUTT);
    no_dashes(cr_);
  }

  void relief_labels() {
    auto mid = [this](const ReportUnreachable& u) -> std::optional<Point> {
      if (u.relief_cut.size() < 2) return std::nullopt;
      return 0.5 * (t_(u.relief_cut.front()) + t_(u.relief_cut.back()));
    };
    for (const auto& g : cluster(in_.unreachable, mid, 24.0)) {
      const ReportUnreachable& u = *g.front();
      const Polyline page = to_page(u.relief_cut, t_, false);
      const Point m = *mid(u);
      if (!visible(m)) continue;
      Point d = page.back() - page.front();
      d = d * (1.0 / std::max(1e-9, geometry::norm(d)));
      const Point n{-d.y, d.x};
      const std::string s = g.size() > 1 ? "relief cuts (" + std::to_string(g.size()) + ")" : "relief cut";
      font(cr_, 7.0, true);
      const double w = text_width(cr_, s) + 2.0;
      std::vector<Point> c;
      for (double along : {0.0, 0.25, -0.25, 0.4, -0.4})
        for (double side : {9.0, -9.0, 18.0, -18.0, 30.0, -30.0})
          c.push_back(m + d * (along * page_length(page)) + n * (side + (side > 0 ? 0.3 : -0.3) * w * std::abs(d.y)));
      place_label(best_spot(grid_, c, w, 9.0), s, kRelief, 7.0);
    }
  }

  void pilot_mark(Point p, bool filled, size_t count) {
    if (!visible(p)) return;
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, p.x, p.y, 5.0, 0.0, 2 * M_PI);
    colour(cr_, filled ? kPilot : kWhite);
    cairo_fill_preserve(cr_);
    colour(cr_, kPilot);
    cairo_set_line_width(cr_, 1.4);
    cairo_stroke(cr_);
    cairo_move_to(cr_, p.x - 8.0, p.y);
    cairo_line_to(cr_, p.x + 8.0, p.y);
    cairo_move_to(cr_, p.x, p.y - 8.0);
    cairo_line_to(cr_, p.x, p.y + 8.0);
    colour(cr_, filled ? kWhite : kPilot);
    cairo_set_line_width(cr_, 1.0);
    cairo_stroke(cr_);
    grid_.mark_rect(around(p, 17.0, 17.0));
    const std::string s = count > 1 ? "pilot holes (" + std::to_string(count) + ")" : "pilot hole";
    font(cr_, 7.0, true);
    const double w = text_width(cr_, s) + 2.0;
    place_label(best_spot(grid_,
                          {p + Point{11.0 + 0.5 * w, -6.0}, p + Point{-11.0 - 0.5 * w, -6.0}, p + Point{0.0, -14.0},
                           p + Point{0.0, 14.0}, p + Point{11.0 + 0.5 * w, 6.0}, p + Point{-11.0 - 0.5 * w, 6.0}},
                          w, 9.0),
                s, kPilot, 7.0);
  }

  // Dotted leads from each proposed pilot hole to the stretch it serves.
  void pilot_leads() {
    for (const auto& u : in_.unreachable) {
      if (!u.pilot_hole || u.points.empty()) continue;
      const Point hole = t_(*u.pilot_hole);
      Point nearest = t_(u.points.front());
      for (const Point& q : u.points)
        if (geometry::distance(t_(q), hole) < geometry::distance(nearest, hole)) nearest = t_(q);
      dashes(cr_, 1.0, 2.5);
      line({hole, nearest}, kPilot, 0.9);
      no_dashes(cr_);
    }
  }

  void pilot_holes() {
    struct Hole {
      Point at;
      bool used;
    };
    std::vector<Hole> holes;
    for (const auto& p : in_.pilot_holes) holes.push_back({p.at, p.used});
    for (const auto& u : in_.unreachable)
      if (u.pilot_hole) holes.push_back({*u.pilot_hole, false});
    // One mark per place: proposed holes that the plan lists as used are drawn filled.
    const auto groups = cluster(holes, [this](const Hole& h) -> std::optional<Point> { return t_(h.at); }, 12.0);
    for (const auto& g : groups) {
      bool used = false;
      std::vector<Point> distinct;
      for (const Hole* h : g) {
        used = used || h->used;
        bool seen = false;
        for (const Point& q : distinct) seen = seen || geometry::distance(q, h->at) < 1e-6;
        if (!seen) distinct.push_back(h->at);
      }
      pilot_mark(t_(g.front()->at), used, distinct.size());
    }
  }

  void start_mark() {
    for (const auto& r : in_.runs) {
      if (r.points.size() < 2) continue;
      const Polyline page = to_page(r.points, t_, false);
      const Point p = page.front();
      if (!visible(p)) return;
      Point u = page.size() > 1 ? page[1] - page[0] : Point{1.0, 0.0};
      u = u * (1.0 / std::max(1e-9, geometry::norm(u)));
      cairo_new_sub_path(cr_);
      cairo_arc(cr_, p.x, p.y, 6.5, 0.0, 2 * M_PI);
      colour(cr_, kWhite);
      cairo_fill_preserve(cr_);
      colour(cr_, kBlack);
      cairo_set_line_width(cr_, 1.6);
      cairo_stroke(cr_);
      cairo_new_sub_path(cr_);
      cairo_arc(cr_, p.x, p.y, 2.6, 0.0, 2 * M_PI);
      cairo_fill(cr_);
      // A heading arrow, so the first move's direction is read at a glance.
      const Point a = p + u * 9.0, b = p + u * 22.0;
      line({a, b}, kBlack, 1.6, 1.0, CAIRO_LINE_CAP_BUTT);
      arrowhead(cr_, b, u, 7.0, kBlack);
      grid_.mark_rect(around(p, 15.0, 15.0));
      font(cr_, 8.0, true);
      const double w = text_width(cr_, "START") + 2.0;
      const Point n{u.y, -u.x};
      std::vector<Point> c;
      for (double side : {1.0, -1.0})
        for (double along : {-0.4, 0.6, -1.0})
          c.push_back(p + n * (side * 13.0) + u * (along * w));
      c.push_back(p - u * (9.0 + 0.5 * w));
      place_label(best_spot(grid_, c, w, 10.0), "START", kBlack, 8.0);
      return;
    }
  }

  void order_badges() {
    std::vector<const ReportSection*> cut;
    for (const auto& s : in_.sections)
      if (s.order >= 0 && loop_points(s.loop)) cut.push_back(&s);
    std::sort(cut.begin(), cut.end(), [](auto* a, auto* b) { return a->order < b->order; });
    constexpr double kR = 6.5;
    for (const ReportSection* s : cut) {
      const Polyline& loop = *loop_points(s->loop);
      const double mid = s->s0 + 0.5 * section_span(*s, loop);
      const Point on = t_(point_at(loop, mid));
      if (!visible(on)) continue;
      const Point u = page_tangent(loop, mid, t_);
      // Waste lies right of the loop's direction (outer CCW, holes CW); right is (-u.y, u.x)
      // with y down. Badges go there first, then to the other side.
      const Point n{-u.y, u.x};
      std::vector<Point> c;
      for (double d : {11.0, 20.0, -11.0, 32.0, -20.0, 46.0})
        for (double along : {0.0, 12.0, -12.0, 24.0, -24.0}) c.push_back(on + n * d + u * along);
      const Point at = best_spot(grid_, c, 2 * kR + 2.0, 2 * kR + 2.0);
      if (geometry::distance(at, on) > 14.0) stroke_line(cr_, {on, at}, type_colour(s->type), 0.6);
      cairo_new_sub_path(cr_);
      cairo_arc(cr_, at.x, at.y, kR, 0.0, 2 * M_PI);
      colour(cr_, kWhite);
      cairo_fill_preserve(cr_);
      colour(cr_, type_colour(s->type));
      cairo_set_line_width(cr_, 1.4);
      cairo_stroke(cr_);
      const std::string n_text = std::to_string(s->order + 1);
      font(cr_, n_text.size() > 2 ? 5.5 : 7.0, true);
      text(cr_, at.x, at.y + 2.5, n_text, kBlack, Align::Centre);
      grid_.mark_rect(around(at, 2 * kR + 2.0, 2 * kR + 2.0));
    }
  }

  void unreachable_labels() {
    // Stretches of one loop close together on the page share one label.
    struct Group {
      int loop;
      BBox box;
      double length = 0.0;
      int count = 0;
      Polyline points;  // on the page
    };
    std::vector<Group> groups;
    for (const auto& u : in_.unreachable) {
      BBox b;
      for (const Point& p : u.points) b.add(t_(p));
      if (b.empty()) continue;
      bool merged = false;
      for (auto& g : groups) {
        if (g.loop == u.loop && b.xmin - 30.0 <= g.box.xmax && b.xmax + 30.0 >= g.box.xmin &&
            b.ymin - 30.0 <= g.box.ymax && b.ymax + 30.0 >= g.box.ymin) {
          g.box.add(b);
          g.length += u.length;
          ++g.count;
          for (const Point& p : u.points) g.points.push_back(t_(p));
          merged = true;
          break;
        }
      }
      if (!merged) {
        groups.push_back({u.loop, b, u.length, 1, {}});
        for (const Point& p : u.points) groups.back().points.push_back(t_(p));
      }
    }
    for (const auto& g : groups) {
      const std::string s = "unreachable " + length_text(g.length) + (g.count > 1 ? " (" + std::to_string(g.count) + ")" : "");
      font(cr_, 7.5, true);
      const double w = text_width(cr_, s) + 2.0;
      if (!visible({0.5 * (g.box.xmin + g.box.xmax), 0.5 * (g.box.ymin + g.box.ymax)})) continue;
      BBox halo = g.box;
      halo.add(Point{g.box.xmin - 5.0, g.box.ymin - 5.0});
      halo.add(Point{g.box.xmax + 5.0, g.box.ymax + 5.0});
      std::vector<Point> c = around_box(halo, w, 10.0);
      for (double d : {60.0, 80.0}) {
        c.push_back({0.5 * (halo.xmin + halo.xmax), halo.ymax + d});
        c.push_back({0.5 * (halo.xmin + halo.xmax), halo.ymin - d});
      }
      const Point at = best_spot(grid_, c, w, 10.0);
      // A label pushed away from its stretch gets a leader, so it is not read as another's.
      const Rect box = around(at, w, 10.0);
      Point target = g.points.front();
      for (const Point& p : g.points)
        if (geometry::distance(p, at) < geometry::distance(target, at)) target = p;
      const Point edge{std::clamp(target.x, box.x, box.x + box.w), std::clamp(target.y, box.y, box.y + box.h)};
      if (geometry::distance(edge, target) > 8.0) stroke_line(cr_, {edge, target}, kUnreachableText, 0.7);
      place_label(at, s, kUnreachableText, 7.5);
    }
  }

  cairo_t* cr_;
  const ReportInput& in_;
  Xform t_;
  InkGrid& grid_;
  Rect view_;
};

// A scale bar at (x, y): the longest 1, 2 or 5 x 10^k mm that fits in `max_w` pt.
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

// ---- details: small, busy places (unreachable stretches, saw-tooth branches) zoomed ----

struct Detail {
  BBox frame;        // drawing mm
  std::string name;  // "A", "B", ...
  std::string why;   // for the page title
};

std::vector<Detail> find_details(const ReportInput& in, const Xform& t) {
  struct Item {
    BBox box;  // drawing mm
    double unreachable = 0.0;
    int unreachable_count = 0;
    int saw_tooth = 0;
  };
  std::vector<Item> items;
  for (const auto& u : in.unreachable) {
    Item it;
    add_points(it.box, u.points);
    it.unreachable = u.length;
    it.unreachable_count = 1;
    if (!it.box.empty()) items.push_back(it);
  }
  for (const auto& s : in.sections) {
    // Only saw-tooth sections that are cut: their branches are what needs a closer look.
    if (s.type != 'S' || s.order < 0 || s.loop < 0 || static_cast<size_t>(s.loop) >= in.loops.size()) continue;
    Item it;
    // The section itself, not its branches: they reach far back along the neighbours.
    add_points(it.box, stretch(in.loops[static_cast<size_t>(s.loop)].points, s.s0, s.s1, s.length));
    it.saw_tooth = 1;
    if (!it.box.empty()) items.push_back(it);
  }
  // Merge items that sit within 20 pt of each other on the overview.
  const double gap = 20.0 / t.scale;
  auto near = [gap](const BBox& a, const BBox& b) {
    return a.xmin - gap <= b.xmax && b.xmin - gap <= a.xmax && a.ymin - gap <= b.ymax && b.ymin - gap <= a.ymax;
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < items.size() && !merged; ++i)
      for (size_t j = i + 1; j < items.size() && !merged; ++j)
        if (near(items[i].box, items[j].box)) {
          items[i].box.add(items[j].box);
          items[i].unreachable += items[j].unreachable;
          items[i].unreachable_count += items[j].unreachable_count;
          items[i].saw_tooth += items[j].saw_tooth;
          items.erase(items.begin() + static_cast<long>(j));
          merged = true;
        }
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.unreachable != b.unreachable ? a.unreachable > b.unreachable : a.saw_tooth > b.saw_tooth;
  });
  std::vector<Detail> out;
  for (const Item& it : items) {
    const double extent = std::max(it.box.width(), it.box.height());
    // Only what is too small to read on the overview, with enough context around it.
    if (extent * t.scale > 30.0) continue;
    const double half = std::max({0.7 * extent, 0.4 * in.summary.rmin, 15.0 / t.scale});
    if (half * t.scale > 35.0) continue;  // an inset would zoom less than about 3x
    const Point c{0.5 * (it.box.xmin + it.box.xmax), 0.5 * (it.box.ymin + it.box.ymax)};
    Detail d;
    d.frame.add(Point{c.x - half, c.y - half});
    d.frame.add(Point{c.x + half, c.y + half});
    d.name = std::string(1, static_cast<char>('A' + out.size()));
    std::string why;
    if (it.unreachable_count > 0)
      why = std::to_string(it.unreachable_count) + " unreachable (" + length_text(it.unreachable) + ")";
    if (it.saw_tooth > 0)
      why += std::string(why.empty() ? "" : ", ") + std::to_string(it.saw_tooth) + " saw-tooth section" +
             (it.saw_tooth > 1 ? "s" : "");
    d.why = why + fmt(" near (%.0f, ", c.x) + fmt("%.0f)", c.y);
    out.push_back(d);
    if (out.size() == 6) break;
  }
  return out;
}

// Marks where the drawing puts lines, before drawing it, so an inset can go where none are.
void mark_geometry(InkGrid& grid, const ReportInput& in, const Xform& t) {
  for (const auto& l : in.loops) grid.mark_line(to_page(l.points, t, true), 6.0);
  for (const auto& c : in.closure) grid.mark_line(to_page(c, t, true), 3.0);
  for (const auto& r : in.runs) grid.mark_line(to_page(r.points, t, false), 6.0);
  for (const auto& u : in.unreachable) {
    grid.mark_line(to_page(u.points, t, false), 12.0);
    grid.mark_line(to_page(u.relief_cut, t, false), 6.0);
    if (u.pilot_hole) grid.mark_rect(around(t(*u.pilot_hole), 60.0, 20.0));
  }
  for (const auto& p : in.pilot_holes) grid.mark_rect(around(t(p.at), 60.0, 20.0));
}

// The largest empty place on the map for an inset, if any: corners first, then anywhere
// (inside a part is fine: a framed inset reads as an inset), nearest the detail it shows.
Rect page_rect(const BBox& b, const Xform& t) {
  const Point a = t(Point{b.xmin, b.ymax}), c = t(Point{b.xmax, b.ymin});
  return {a.x, a.y, c.x - a.x, c.y - a.y};
}

// The drawing part of an inset: below its title, above its scale bar.
Rect inset_inner(const Rect& box) { return {box.x, box.y + 14.0, box.w, box.h - 36.0}; }

std::optional<Rect> inset_spot(const ReportInput& in, const Xform& t, const Rect& area, const BBox& frame) {
  const Rect shown = page_rect(frame, t);
  InkGrid grid(area);
  mark_geometry(grid, in, t);
  // Room between the inset and the place it shows, for the connector.
  grid.mark_rect({shown.x - 16.0, shown.y - 16.0, shown.w + 32.0, shown.h + 32.0});
  const Point near{shown.x + 0.5 * shown.w, shown.y + 0.5 * shown.h};
  grid.freeze();
  for (double f : {0.46, 0.40, 0.34, 0.28, 0.24}) {
    const double side = f * std::min(area.w, area.h);
    const double w = side * 1.15, h = side;
    // An inset that magnifies less than 2.5x shows little the overview does not.
    if (fit(frame, inset_inner({0.0, 0.0, w, h}), kInsetPad).scale < 2.5 * t.scale) break;
    constexpr double m = 5.0;
    const Rect corners[] = {{area.x + area.w - w - m, area.y + area.h - h - m, w, h},
                            {area.x + area.w - w - m, area.y + m, w, h},
                            {area.x + m, area.y + area.h - h - m, w, h},
                            {area.x + m, area.y + m, w, h}};
    constexpr int kEmptyEnough = 4;  // a few cells of ink
    for (const Rect& r : corners)
      if (grid.cost(r) < kEmptyEnough) return r;
    std::optional<Rect> best;
    double best_d = 1e300;
    for (double y = area.y + m; y + h <= area.y + area.h - m; y += 8.0)
      for (double x = area.x + m; x + w <= area.x + area.w - m; x += 8.0) {
        const Rect r{x, y, w, h};
        const double d = geometry::distance(Point{x + 0.5 * w, y + 0.5 * h}, near);
        if (d < best_d && grid.cost(r) < kEmptyEnough) {
          best_d = d;
          best = r;
        }
      }
    if (best) return best;
  }
  return std::nullopt;
}

void frame_box(cairo_t* cr, const Rect& r, Rgb c, double width) {
  cairo_rectangle(cr, r.x, r.y, r.w, r.h);
  colour(cr, c);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

// The detail's place on the overview: a box with its letter.
void detail_marker(cairo_t* cr, const Detail& d, const Xform& t) {
  const Rect r = page_rect(d.frame, t);
  dashes(cr, 2.0, 1.5);
  frame_box(cr, r, kGrey, 0.8);
  no_dashes(cr);
  font(cr, 8.0, true);
  label(cr, r.x + 1.0, r.y - 3.0, d.name, kGrey);
}

void draw_inset(cairo_t* cr, const ReportInput& in, const Detail& d, const Rect& box, const Xform& overview) {
  // A connector from the marked box on the overview to the inset's nearest corner.
  const Rect m = page_rect(d.frame, overview);
  auto corners = [](const Rect& r) {
    return std::vector<Point>{{r.x, r.y}, {r.x + r.w, r.y}, {r.x, r.y + r.h}, {r.x + r.w, r.y + r.h}};
  };
  Point from = m.x < box.x ? Point{m.x + m.w, m.y} : Point{m.x, m.y}, to{box.x, box.y};
  for (Point a : corners(m))
    for (Point b : corners(box))
      if (geometry::distance(a, b) < geometry::distance(from, to)) from = a, to = b;
  dashes(cr, 2.0, 1.5);
  stroke_line(cr, {from, to}, kGrey, 0.6);
  no_dashes(cr);
  detail_marker(cr, d, overview);

  cairo_rectangle(cr, box.x, box.y, box.w, box.h);
  colour(cr, kWhite);
  cairo_fill(cr);
  const Rect inner = inset_inner(box);
  const Xform t = fit(d.frame, inner, kInsetPad);
  cairo_save(cr);
  cairo_rectangle(cr, inner.x, inner.y, inner.w, inner.h);
  cairo_clip(cr);
  InkGrid grid(inner);
  MapPainter(cr, in, t, grid, inner).draw();
  cairo_restore(cr);
  frame_box(cr, box, kGrey, 0.9);
  font(cr, 8.0, true);
  text(cr, box.x + 4.0, box.y + 10.0, "Detail " + d.name + fmt(", %.1fx", t.scale / overview.scale), kGrey);
  scale_bar(cr, t, box.x + 8.0, box.y + box.h - 18.0, 70.0, false);
}


// ---- the side panel: title block and legend ----

class Panel {
 public:
  Panel(cairo_t* cr, double x, double y, double w) : cr_(cr), x_(x), y_(y), w_(w) {}
  double y() const { return y_; }

  void heading(const std::string& s) {
    font(cr_, 9.0, true);
    text(cr_, x_, y_ + 9.0, s, kBlack);
    y_ += 13.0;
    cairo_move_to(cr_, x_, y_ - 1.0);
    cairo_line_to(cr_, x_ + w_, y_ - 1.0);
    colour(cr_, kRule);
    cairo_set_line_width(cr_, 0.6);
    cairo_stroke(cr_);
    y_ += 3.0;
  }

  void row(const std::string& key, const std::string& value, Rgb c = kBlack, bool bold = false) {
    constexpr double kKey = 62.0;
    font(cr_, 7.5);
    text(cr_, x_, y_ + 7.5, key, kGrey);
    font(cr_, 7.5, bold);
    const auto lines = wrap(cr_, value, w_ - kKey);
    for (size_t i = 0; i < lines.size(); ++i) {
      text(cr_, x_ + kKey, y_ + 7.5, lines[i], c);
      y_ += i + 1 < lines.size() ? 9.0 : 0.0;
    }
    y_ += 10.5;
  }

  void gap(double d) { y_ += d; }

  // A legend entry: a sample drawn by `sample` into a 30 x 10 pt box, then words.
  template <typename F>
  void entry(const std::string& words, F sample) {
    constexpr double kSample = 34.0;
    cairo_save(cr_);
    sample(x_, y_ + 1.0, 30.0, 10.0);
    cairo_restore(cr_);
    font(cr_, 7.5);
    const auto lines = wrap(cr_, words, w_ - kSample);
    for (size_t i = 0; i < lines.size(); ++i) {
      text(cr_, x_ + kSample, y_ + 8.5, lines[i], kBlack);
      if (i + 1 < lines.size()) y_ += 9.0;
    }
    y_ += 13.0;
  }

 private:
  cairo_t* cr_;
  double x_, y_, w_;
};

std::string section_counts(const ReportInput& in) {
  int n[4] = {0, 0, 0, 0};
  for (const auto& s : in.sections) {
    const size_t k = std::string("OCIS").find(s.type);
    if (k != std::string::npos) ++n[k];
  }
  return std::to_string(in.sections.size()) + " (O " + std::to_string(n[0]) + ", C " + std::to_string(n[1]) +
         ", I " + std::to_string(n[2]) + ", S " + std::to_string(n[3]) + ")";
}

double unreachable_length(const ReportInput& in) {
  double len = 0.0;
  for (const auto& u : in.unreachable) len += u.length;
  return len;
}

void title_block(Panel& p, const ReportInput& in, bool more_pages) {
  const ReportSummary& s = in.summary;
  p.heading("Plan");
  p.row("Source", basename_of(s.source_file));
  if (!s.units.empty()) p.row("Units", s.units);
  if (!s.tool.empty()) p.row("Tool", s.tool);
  p.row("Rmin", fmt("%g mm", s.rmin));
  p.row("Feed", s.feed > 0.0 ? fmt("%g mm/s", s.feed) : "not given");
  if (s.kerf > 0.0) p.row("Kerf", fmt("%g mm", s.kerf));
  p.row("Loops", std::to_string(in.loops.size()) + " in " + std::to_string(in.parts.size()) +
                     (in.parts.size() == 1 ? " part" : " parts"));
  p.row("Sections", section_counts(in));
  // One unit for the four lengths, so they compare at a glance.
  const double total = s.cutting + s.reversing + s.link;
  auto len = [total](double mm) { return total >= 1000.0 ? fmt("%.3f m", mm / 1000.0) : fmt("%.1f mm", mm); };
  p.row("Cut", len(s.cutting));
  p.row("Reversed", len(s.reversing));
  p.row("Linked", len(s.link));
  p.row("Total travel", len(total));
  p.row("Est. time", duration_text(s.duration) + (s.feed > 0.0 ? fmt(" at %g mm/s", s.feed) : ""));
  if (s.complete) {
    p.row("Complete", "yes: every point of the curve is cut", kConvex, true);
  } else {
    const std::string n = std::to_string(in.unreachable.size());
    p.row("Complete", "NO: " + n + (in.unreachable.size() == 1 ? " stretch" : " stretches") + " (" +
                          length_text(unreachable_length(in)) + ") unreachable, in orange",
          kUnreachableText, true);
  }
  constexpr size_t kShown = 3;
  for (size_t i = 0; i < s.warnings.size() && i < kShown; ++i) p.row(i == 0 ? "Warnings" : "", s.warnings[i], kReverse);
  if (s.warnings.size() > kShown)
    p.row("", "and " + std::to_string(s.warnings.size() - kShown) + " more " +
                  (more_pages ? "on the last page" : "in the plan summary"),
          kReverse);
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

// ---- pages ----

void page_start(cairo_t* cr) {
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, kPageWidth, kPageHeight);
  colour(cr, kWhite);
  cairo_fill(cr);
  cairo_restore(cr);
}

void page_header(cairo_t* cr, const ReportInput& in, const std::string& what, int page) {
  font(cr, 15.0, true);
  const double w = text(cr, kMargin, kMargin + 12.0, "Cut plan: " + basename_of(in.summary.source_file), kBlack);
  font(cr, 10.0);
  text(cr, kMargin + w + 10.0, kMargin + 12.0, what, kGrey);
  font(cr, 7.0);
  std::string foot = "kerf " + (in.summary.kerf_version.empty() ? std::string("?") : in.summary.kerf_version) +
                     " · lengths in mm, x right, y up · page " + std::to_string(page);
  text(cr, kPageWidth - kMargin, kPageHeight - 14.0, foot, kGrey, Align::Right);
}

void status_line(cairo_t* cr, const ReportInput& in) {
  font(cr, 9.5, true);
  const double y = kMargin + 28.0;
  if (in.summary.complete) {
    text(cr, kMargin, y, "Complete: every point of the target curve is cut.", kConvex);
  } else {
    bool remedy = false;
    for (const auto& u : in.unreachable) remedy = remedy || u.pilot_hole || !u.relief_cut.empty();
    text(cr, kMargin, y,
         "Incomplete: " + length_text(unreachable_length(in)) + " of the curve cannot be reached (orange). " +
             (remedy ? "See the pilot holes and relief cuts proposed." : "No pilot hole or relief cut was found."),
         kUnreachableText);
  }
}

void draw_map_page(cairo_t* cr, const ReportInput& in, const BBox& frame, const std::string& what, int page,
                   bool more_pages, const std::vector<Detail>& details, bool inset) {
  page_start(cr);
  page_header(cr, in, what, page);
  status_line(cr, in);
  const Rect area = map_area();
  const Xform t = fit(frame, area);
  std::optional<Rect> spot;
  if (inset && !details.empty()) {
    spot = inset_spot(in, t, area, details.front().frame);
  }
  cairo_save(cr);
  cairo_rectangle(cr, area.x, area.y, area.w, area.h);
  cairo_clip(cr);
  InkGrid grid(area);
  if (spot) grid.mark_rect(*spot);
  for (const Detail& d : details) {
    const Rect r = page_rect(d.frame, t);
    grid.mark_line({{r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, r.y + r.h}, {r.x, r.y + r.h}, {r.x, r.y}}, 2.0);
    grid.mark_rect({r.x, r.y - 11.0, 9.0, 10.0});  // its letter
  }
  MapPainter(cr, in, t, grid, area).draw();
  // Every detail is marked where it is; the first also gets the inset when a corner is free.
  for (size_t i = 0; i < details.size(); ++i)
    if (!(spot && i == 0)) detail_marker(cr, details[i], t);
  if (spot) draw_inset(cr, in, details.front(), *spot, t);
  cairo_restore(cr);
  frame_box(cr, area, kRule, 0.6);
  scale_bar(cr, t, area.x + 4.0, area.y + area.h + 14.0, 150.0, true);
  Panel panel(cr, kPageWidth - kMargin - kPanelWidth, kMapTop, kPanelWidth);
  title_block(panel, in, more_pages);
  panel.gap(6.0);
  legend(panel, cr);
}

// ---- tables (PDF) ----

struct Column {
  const char* title;
  double width;
  Align align;
};

class Table {
 public:
  Table(cairo_t* cr, const ReportInput& in, const DocumentHooks& hooks, int& page)
      : cr_(cr), in_(in), hooks_(hooks), page_(page) {}

  void begin(const std::string& title, std::vector<Column> cols) {
    cols_ = std::move(cols);
    title_ = title;
    if (y_ + 60.0 > kPageHeight - 40.0) new_page();
    if (hooks_.bookmark) hooks_.bookmark(title, page_);
    font(cr_, 11.0, true);
    text(cr_, kMargin, y_ + 11.0, title, kBlack);
    y_ += 20.0;
    header();
  }

  // One row; `swatch` colours a small bar before the first cell.
  void row(const std::vector<std::string>& cells, const Rgb* swatch = nullptr, Rgb c = kBlack) {
    constexpr double kRow = 12.0;
    font(cr_, 7.5);
    std::vector<std::vector<std::string>> lines;
    size_t height = 1;
    for (size_t i = 0; i < cols_.size() && i < cells.size(); ++i) {
      lines.push_back(wrap(cr_, cells[i], cols_[i].width - 6.0));
      if (lines.back().empty()) lines.back().push_back("");
      height = std::max(height, lines.back().size());
    }
    const double h = kRow + 9.0 * static_cast<double>(height - 1);
    if (y_ + h > kPageHeight - 40.0) {
      new_page();
      header();
    }
    if (stripe_) {
      cairo_rectangle(cr_, kMargin, y_, total_width(), h);
      cairo_set_source_rgb(cr_, 0.96, 0.96, 0.96);
      cairo_fill(cr_);
    }
    stripe_ = !stripe_;
    double x = kMargin;
    font(cr_, 7.5);
    for (size_t i = 0; i < lines.size(); ++i) {
      double cx = x + 3.0;
      if (i == 0 && swatch) {
        cairo_rectangle(cr_, cx, y_ + 3.0, 10.0, 6.0);
        colour(cr_, *swatch);
        cairo_fill(cr_);
        cx += 14.0;
      }
      for (size_t k = 0; k < lines[i].size(); ++k) {
        const double ty = y_ + 8.5 + 9.0 * static_cast<double>(k);
        if (cols_[i].align == Align::Right) text(cr_, x + cols_[i].width - 3.0, ty, lines[i][k], c, Align::Right);
        else text(cr_, cx, ty, lines[i][k], c);
      }
      x += cols_[i].width;
    }
    y_ += h;
  }

  void gap(double d) { y_ += d; }

  void start() { first_page(); }

 private:
  double total_width() const {
    double w = 0.0;
    for (const auto& c : cols_) w += c.width;
    return w;
  }

  void first_page() {
    page_start(cr_);
    page_header(cr_, in_, "sections and stretches", page_);
    y_ = kMapTop - 20.0;
  }

  void new_page() {
    hooks_.next_page();
    ++page_;
    first_page();
    if (!title_.empty()) {
      font(cr_, 11.0, true);
      text(cr_, kMargin, y_ + 11.0, title_ + " (continued)", kBlack);
      y_ += 20.0;
    }
  }

  void header() {
    font(cr_, 7.5, true);
    double x = kMargin;
    for (const auto& c : cols_) {
      if (c.align == Align::Right) text(cr_, x + c.width - 3.0, y_ + 8.0, c.title, kBlack, Align::Right);
      else text(cr_, x + 3.0, y_ + 8.0, c.title, kBlack);
      x += c.width;
    }
    y_ += 11.0;
    cairo_move_to(cr_, kMargin, y_);
    cairo_line_to(cr_, kMargin + total_width(), y_);
    colour(cr_, kBlack);
    cairo_set_line_width(cr_, 0.6);
    cairo_stroke(cr_);
    y_ += 1.5;
    stripe_ = false;
  }

  cairo_t* cr_;
  const ReportInput& in_;
  const DocumentHooks& hooks_;
  int& page_;
  std::vector<Column> cols_;
  std::string title_;
  double y_ = 0.0;
  bool stripe_ = false;
};

void draw_tables(cairo_t* cr, const ReportInput& in, const DocumentHooks& hooks, int& page) {
  Table t(cr, in, hooks, page);
  t.start();
  std::vector<const ReportSection*> secs;
  for (const auto& s : in.sections) secs.push_back(&s);
  std::stable_sort(secs.begin(), secs.end(), [](auto* a, auto* b) {
    if ((a->order < 0) != (b->order < 0)) return a->order >= 0;
    return a->order < b->order;
  });
  t.begin("Sections in cutting order",
          {{"Type", 110, Align::Left}, {"Order", 45, Align::Right}, {"Section id", 60, Align::Right},
           {"Loop", 40, Align::Right}, {"Part", 40, Align::Right}, {"From s (mm)", 70, Align::Right},
           {"To s (mm)", 70, Align::Right}, {"Length (mm)", 70, Align::Right}, {"Time (s)", 60, Align::Right},
           {"Direction", 110, Align::Left}});
  for (const ReportSection* s : secs) {
    const Rgb sw = type_colour(s->type);
    int part = -1;
    if (s->loop >= 0 && static_cast<size_t>(s->loop) < in.loops.size()) part = in.loops[static_cast<size_t>(s->loop)].part;
    const std::string dir = s->direction > 0 ? "along the loop" : s->direction < 0 ? "against the loop" : "not followed";
    t.row({std::string(type_name(s->type)) + " (" + s->type + ")", s->order >= 0 ? std::to_string(s->order + 1) : "not cut",
           std::to_string(s->id), std::to_string(s->loop), part >= 0 ? std::to_string(part) : "-", fmt("%.1f", s->s0),
           fmt("%.1f", s->s1), fmt("%.1f", s->length), fmt("%.1f", s->time), dir},
          &sw);
  }
  if (!in.unreachable.empty()) {
    t.gap(14.0);
    t.begin("Unreachable stretches (orange on the drawing)",
            {{"#", 25, Align::Right}, {"Loop", 35, Align::Right}, {"From s", 50, Align::Right},
             {"To s", 50, Align::Right}, {"Length (mm)", 60, Align::Right}, {"Near (x, y) mm", 95, Align::Left},
             {"Remedy", 150, Align::Left}, {"Reason", 320, Align::Left}});
    for (size_t i = 0; i < in.unreachable.size(); ++i) {
      const auto& u = in.unreachable[i];
      std::string near = u.points.empty() ? "-" : fmt("(%.1f, ", u.points.front().x) + fmt("%.1f)", u.points.front().y);
      std::string remedy;
      if (u.pilot_hole) remedy = "pilot hole at " + fmt("(%.1f, ", u.pilot_hole->x) + fmt("%.1f)", u.pilot_hole->y);
      if (!u.relief_cut.empty()) remedy += std::string(remedy.empty() ? "" : "; ") + "relief cut";
      if (remedy.empty()) remedy = "none found";
      t.row({std::to_string(i + 1), std::to_string(u.loop), fmt("%.1f", u.s0), fmt("%.1f", u.s1), fmt("%.1f", u.length),
             near, remedy, u.reason},
            nullptr, kBlack);
    }
  }
  if (!in.links.empty()) {
    t.gap(14.0);
    t.begin("Links (yellow on the drawing)", {{"Link", 40, Align::Right}, {"Kind", 100, Align::Left},
                                              {"From section", 80, Align::Right}, {"To section", 80, Align::Right},
                                              {"Length (mm)", 80, Align::Right}});
    for (const auto& l : in.links)
      t.row({std::to_string(l.id), l.kind, l.from_section >= 0 ? std::to_string(l.from_section) : "-",
             l.to_section >= 0 ? std::to_string(l.to_section) : "-", fmt("%.1f", l.length)});
  }
  if (!in.summary.warnings.empty()) {
    t.gap(14.0);
    t.begin("Warnings", {{"#", 25, Align::Right}, {"Warning", 760, Align::Left}});
    for (size_t i = 0; i < in.summary.warnings.size(); ++i) t.row({std::to_string(i + 1), in.summary.warnings[i]});
  }
}

BBox part_frame(const ReportInput& in, const ReportPart& part) {
  BBox b;
  auto add_loop = [&](int l) {
    if (l >= 0 && static_cast<size_t>(l) < in.loops.size()) add_points(b, in.loops[static_cast<size_t>(l)].points);
  };
  add_loop(part.outer);
  for (int h : part.holes) add_loop(h);
  // A little of the surroundings, so links and marks near the part show.
  const double pad = 0.08 * std::max(b.width(), b.height());
  if (!b.empty()) {
    b.add(Point{b.xmin - pad, b.ymin - pad});
    b.add(Point{b.xmax + pad, b.ymax + pad});
  }
  return b;
}

}  // namespace

ReportColour colour_of(char what) {
  Rgb c = kWhite;
  double alpha = 1.0;
  switch (what) {
    case 'O': case 'C': case 'I': case 'S': case 'L': c = type_colour(what); break;
    case 'R': c = kReverse; break;
    case 'U': c = kUnreachable, alpha = 0.55; break;
    case 'P': c = kPilot; break;
    case 'X': c = kRelief; break;
    case 'K': c = kClosure; break;
    default: break;
  }
  auto over_white = [alpha](double v) { return static_cast<int>(std::lround(255.0 * (1.0 - alpha * (1.0 - v)))); };
  return {over_white(c.r), over_white(c.g), over_white(c.b)};
}

ReportLayout layout_of_overview(const ReportInput& in) {
  const Xform t = fit(everything(in), map_area());
  return {kPageWidth, kPageHeight, t.scale, t.x0, t.y0};
}

void draw_document(cairo_t* cr, const ReportInput& in, bool all_pages, const DocumentHooks& hooks) {
  int page = 1;
  const BBox all = everything(in);
  std::vector<Detail> details = find_details(in, fit(all, map_area()));
  // One page shows one detail, in its inset; the PDF gives each its own page as well.
  if (!all_pages && details.size() > 1) details.resize(1);
  if (hooks.bookmark) hooks.bookmark("Overview", page);
  draw_map_page(cr, in, all, "overview", page, all_pages, details, true);
  if (!all_pages) return;
  for (const Detail& d : details) {
    hooks.next_page();
    ++page;
    if (hooks.bookmark) hooks.bookmark("Detail " + d.name, page);
    draw_map_page(cr, in, d.frame, "detail " + d.name + ": " + d.why, page, true, {}, false);
  }
  if (in.parts.size() > 1)
    for (size_t i = 0; i < in.parts.size(); ++i) {
      hooks.next_page();
      ++page;
      const std::string what = "part " + std::to_string(i + 1) + " of " + std::to_string(in.parts.size());
      if (hooks.bookmark) hooks.bookmark("Part " + std::to_string(i + 1), page);
      draw_map_page(cr, in, part_frame(in, in.parts[i]), what, page, true, {}, false);
    }
  hooks.next_page();
  ++page;
  draw_tables(cr, in, hooks, page);
}

}  // namespace kerf::exporters::detail
