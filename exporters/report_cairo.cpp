// Drawing primitives in page units (report_cairo.hpp).
#include "exporters/report_cairo.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

namespace kerf::exporters::detail {

namespace {

// geometry::distance(a, b) >= kMinStep, without the hypot where the answer is plain: the
// distance is at least the larger of |dx| and |dy| and at most their sum.
bool step_apart(Point a, Point b) {
  const double dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
  if (std::max(dx, dy) >= kMinStep) return true;
  if (dx + dy < 0.9 * kMinStep) return false;
  return geometry::distance(a, b) >= kMinStep;
}

// Whether the segment's box meets r.
bool segment_near(Point a, Point b, const Rect& r) {
  return std::max(a.x, b.x) >= r.x && std::min(a.x, b.x) <= r.x + r.w && std::max(a.y, b.y) >= r.y &&
         std::min(a.y, b.y) <= r.y + r.h;
}

bool inside(Point p, const Rect& r) { return p.x >= r.x && p.x <= r.x + r.w && p.y >= r.y && p.y <= r.y + r.h; }

void line_style(cairo_t* cr, Rgb c, double width, double alpha, cairo_line_cap_t cap) {
  colour(cr, c, alpha);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, cap);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
}

}  // namespace

Polyline to_page(const Polyline& pts, const Xform& t, bool closed) {
  Polyline out;
  out.reserve(pts.size() + 1);
  for (const Point& p : pts) {
    const Point q = t(p);
    if (out.empty() || step_apart(q, out.back())) out.push_back(q);
  }
  if (!pts.empty()) {
    const Point last = t(closed ? pts.front() : pts.back());
    if (out.size() < 2 || out.back() != last) out.push_back(last);
  }
  return out;
}

// A sleeve
// from each kept point: every later candidate narrows the sector of directions in which
// the line may go on (within kFlatness of it), and a candidate outside the sector, or
// nearer the kept point than one before it, ends the stretch at the one before.
Polyline flatten(const Polyline& c) {
  if (c.size() < 3) return c;
  Polyline out{c.front()};
  Point anchor = c.front();
  Point lo{0, 0}, hi{0, 0}, first{0, 0};  // the sector's edges and the first direction (unit)
  bool open = true;                       // no bound yet: every direction is allowed
  double rmax = 0.0;
  // Narrows the sector by the candidate at unit direction u, distance r (r > kFlatness).
  auto narrow = [&](Point u, double r) {
    const double sn = kFlatness / r, cs = std::sqrt(1.0 - sn * sn);
    const Point a{u.x * cs + u.y * sn, -u.x * sn + u.y * cs};  // turned by -asin(sn)
    const Point b{u.x * cs - u.y * sn, u.x * sn + u.y * cs};   // and by +asin(sn)
    if (open) {
      lo = a, hi = b, first = u, open = false;
      return;
    }
    if (geometry::cross(lo, a) > 0) lo = a;
    if (geometry::cross(b, hi) > 0) hi = b;
  };
  for (size_t k = 1; k < c.size(); ++k) {
    const Point d = c[k] - anchor;
    const double r = geometry::norm(d);
    bool fits = r >= rmax;
    if (fits && r > kFlatness && !open)
      fits = geometry::dot(d, first) > 0 && geometry::cross(lo, d) >= 0 && geometry::cross(d, hi) >= 0;
    if (!fits) {  // the stretch ends at the candidate before; this one starts the next sleeve
      anchor = c[k - 1];
      out.push_back(anchor);
      open = true;
      const Point e = c[k] - anchor;
      rmax = geometry::norm(e);
      if (rmax > kFlatness) narrow(e * (1.0 / rmax), rmax);
      continue;
    }
    rmax = r;
    if (r > kFlatness) narrow(d * (1.0 / r), r);
  }
  out.push_back(c.back());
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

void ringed_disc(cairo_t* cr, double cx, double cy, double r, Rgb ring) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, cx, cy, r, 0.0, 2 * M_PI);
  colour(cr, kWhite);
  cairo_fill_preserve(cr);
  colour(cr, ring);
  cairo_set_line_width(cr, 1.3);
  cairo_stroke(cr);
}

void stroke_line(cairo_t* cr, const Polyline& page, Rgb c, double width, double alpha, cairo_line_cap_t cap) {
  if (page.size() < 2) return;
  trace(cr, flatten(page));
  line_style(cr, c, width, alpha, cap);
  cairo_stroke(cr);
}

namespace {

// The part [t0, t1] of segment a-b (t from 0 at a to 1 at b) inside r, by Liang-Barsky; none
// when the segment misses r.
std::optional<std::pair<double, double>> clip_segment(Point a, Point b, const Rect& r) {
  double t0 = 0.0, t1 = 1.0;
  const Point d = b - a;
  auto edge = [&](double p, double q) {  // the constraint p t <= q
    if (p == 0.0) return q >= 0.0;
    const double t = q / p;
    if (p < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    return t0 <= t1;
  };
  if (edge(-d.x, a.x - r.x) && edge(d.x, r.x + r.w - a.x) && edge(-d.y, a.y - r.y) && edge(d.y, r.y + r.h - a.y))
    return std::make_pair(t0, t1);
  return std::nullopt;
}

// A dashed line's stretches within `keep`, each stroked on its own with the dash offset that
// the whole line has where the stretch begins (the length before it, along the flattened
// line): a long dashed line (a pilot lead across the sheet, 1 100 dashes) is no longer dashed
// in full by Cairo on every part page for the few dashes that show. Where it shows, it is the
// same line up to the rounding of the lengths (far below a pixel). Strokes are laid one
// after the other: for an opaque line, overlaps look the same.
void stroke_dashed_within(cairo_t* cr, const Polyline& line, const Rect& keep) {
  const int count = cairo_get_dash_count(cr);
  std::vector<double> pattern(static_cast<size_t>(count));
  double offset = 0.0;
  cairo_get_dash(cr, pattern.data(), &offset);
  double along = 0.0;  // length of the line before line[i]
  bool open = false;   // a stretch is traced and not yet stroked
  auto finish = [&] {
    if (open) cairo_stroke(cr);
    open = false;
  };
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Point a = line[i], b = line[i + 1];
    const double len = geometry::distance(a, b);
    const auto part = clip_segment(a, b, keep);
    if (!part) {
      finish();
    } else {
      const auto [t0, t1] = *part;
      if (t0 > 0.0) finish();
      if (!open) {
        cairo_set_dash(cr, pattern.data(), count, offset + along + t0 * len);
        const Point p = t0 > 0.0 ? a + (b - a) * t0 : a;
        cairo_move_to(cr, p.x, p.y);
        open = true;
      }
      const Point q = t1 < 1.0 ? a + (b - a) * t1 : b;
      cairo_line_to(cr, q.x, q.y);
      if (t1 < 1.0) finish();
    }
    along += len;
  }
  finish();
  cairo_set_dash(cr, pattern.data(), count, offset);
}

}  // namespace

void stroke_line_within(cairo_t* cr, const Polyline& page, const Rect& keep, Rgb c, double width, double alpha,
                        cairo_line_cap_t cap) {
  if (page.size() < 2) return;
  const Polyline line = flatten(page);
  if (cairo_get_dash_count(cr) > 0) {
    if (alpha < 1.0) return stroke_line(cr, page, c, width, alpha, cap);  // overlaps would darken
    line_style(cr, c, width, alpha, cap);
    return stroke_dashed_within(cr, line, keep);
  }
  bool traced = false;
  for (size_t i = 0; i + 1 < line.size();) {
    if (!segment_near(line[i], line[i + 1], keep)) {
      ++i;
      continue;
    }
    cairo_move_to(cr, line[i].x, line[i].y);
    for (; i + 1 < line.size() && segment_near(line[i], line[i + 1], keep); ++i)
      cairo_line_to(cr, line[i + 1].x, line[i + 1].y);
    traced = true;
  }
  if (!traced) return;
  line_style(cr, c, width, alpha, cap);
  cairo_stroke(cr);  // the stretches in one stroke: where they overlap, the alpha is laid once
}

void dashes(cairo_t* cr, double on, double off) {
  const double d[2] = {on, off};
  cairo_set_dash(cr, d, 2, 0.0);
}
void no_dashes(cairo_t* cr) { cairo_set_dash(cr, nullptr, 0, 0.0); }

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

void arrows_along(cairo_t* cr, const Polyline& page, Rgb c, double size, double spacing, double min_len,
                  const Rect* keep) {
  const double len = page_length(page);
  if (len < min_len) return;
  const int count = std::max(1, static_cast<int>(std::floor(len / spacing)));
  const double step = len / count;
  double target = 0.5 * step, acc = 0.0;
  for (size_t i = 1; i < page.size() && target < len; ++i) {
    const double d = geometry::distance(page[i - 1], page[i]);
    while (d > 0.0 && acc + d >= target && target < len) {
      const Point u = (page[i] - page[i - 1]) * (1.0 / d);
      const Point at = page[i - 1] + u * (target - acc);
      if (!keep || inside(at, *keep)) arrowhead(cr, at, u, size, c);
      target += step;
    }
    acc += d;
  }
}

void frame_box(cairo_t* cr, const Rect& r, Rgb c, double width) {
  cairo_rectangle(cr, r.x, r.y, r.w, r.h);
  colour(cr, c);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

// A line's width is the sum of its words' and spaces' advances, so each word is measured once:
// measuring the whole line again for every word it takes was a quarter of the sheet's PDF (600
// unreachable reasons of 40 words each). Where the sum lies within kWrapExactPt of the
// limit, the candidate line is measured whole, so every break falls where measuring each
// candidate put it.
std::vector<std::string> wrap(cairo_t* cr, const std::string& s, double width, WordWidths* widths) {
  constexpr double kWrapExactPt = 1e-6;  // far above the rounding of a sum of advances
  std::vector<std::string> lines;
  std::string line, word;
  double line_w = 0.0;
  const double space_w = text_width(cr, " ");
  auto flush_word = [&] {
    if (word.empty()) return;
    double word_w = 0.0;
    if (!widths) {
      word_w = text_width(cr, word);
    } else if (const auto known = widths->find(word); known != widths->end()) {
      word_w = known->second;
    } else {
      word_w = text_width(cr, word);
      widths->emplace(word, word_w);
    }
    if (line.empty()) {
      line = word;
      line_w = word_w;
    } else {
      double candidate_w = line_w + space_w + word_w;
      if (std::abs(candidate_w - width) <= kWrapExactPt) candidate_w = text_width(cr, line + " " + word);
      if (candidate_w > width) {
        lines.push_back(line);
        line = word;
        line_w = word_w;
      } else {
        line += ' ';
        line += word;
        line_w = candidate_w;
      }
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

}  // namespace kerf::exporters::detail
