#include "exporters/gcode.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

namespace kerf::exporters {
namespace {

using geometry::Point;
using geometry::Pose;
constexpr double kPi = std::numbers::pi;
// Path vertices closer than this are one vertex (as in the time law).
constexpr double kSameVertex = 1e-6;  // mm
// A vertex's row in the trajectory: exact in memory, 7e-7 mm off after a file round trip
// (6 decimals).
constexpr double kRowMatch = 1e-6;  // mm
// A vertex lies on an exact line or arc of the plan (they were sampled from it).
constexpr double kOnExact = 1e-6;  // mm
// Dwells shorter than this are not worth a G4 (the P word has 3 decimals).
constexpr double kMinDwell = 5e-4;  // s
// Fitting cost is quadratic in the vertices of one move: cap them.
constexpr size_t kMaxFitVertices = 400;

double unwrap_near(double theta, double ref) { return ref + std::remainder(theta - ref, 2 * kPi); }

struct Vertex {
  Pose pose;  // heading unwrapped along the program
  double arrive = 0.0, depart = 0.0;
  bool stop = false;  // the trajectory stops here: moves end here, never pass through
};

// An exact line or arc of the plan (planner::DubinsSegment).
struct Prim {
  bool arc = false;
  Pose start;
  double len = 0.0;
  Point c;
  double r = 0.0;
  double sweep = 0.0;  // signed
  // Derived once (finish()): a line's direction, an arc's start angle, and a box that every
  // point param_on accepts lies in (the segment's, or the whole circle's, grown by
  // kNearBox), so that the many points that lie nowhere near are passed over cheaply.
  Point dir{1.0, 0.0};
  double a0 = 0.0;
  double xmin = 0.0, ymin = 0.0, xmax = 0.0, ymax = 0.0;
};

// More than kOnExact across a line and beyond its ends (2 kOnExact at most) or off a circle.
constexpr double kNearBox = 10 * kOnExact;

void finish(Prim& q) {
  if (!q.arc) {
    q.dir = {std::cos(q.start.theta), std::sin(q.start.theta)};
    const Point e = q.start.p + q.dir * q.len;
    q.xmin = std::min(q.start.p.x, e.x), q.xmax = std::max(q.start.p.x, e.x);
    q.ymin = std::min(q.start.p.y, e.y), q.ymax = std::max(q.start.p.y, e.y);
  } else {
    q.a0 = std::atan2(q.start.p.y - q.c.y, q.start.p.x - q.c.x);
    q.xmin = q.c.x - q.r, q.xmax = q.c.x + q.r, q.ymin = q.c.y - q.r, q.ymax = q.c.y + q.r;
  }
  q.xmin -= kNearBox, q.ymin -= kNearBox, q.xmax += kNearBox, q.ymax += kNearBox;
}

// Arc length from the primitive's start to p, when p lies on it.
std::optional<double> param_on(const Prim& q, Point p) {
  if (p.x < q.xmin || p.x > q.xmax || p.y < q.ymin || p.y > q.ymax) return std::nullopt;
  if (!q.arc) {
    const Point t = q.dir;
    const Point d = p - q.start.p;
    const double along = geometry::dot(d, t);
    if (std::abs(geometry::cross(t, d)) > kOnExact || along < -kOnExact || along > q.len + kOnExact)
      return std::nullopt;
    return std::clamp(along, 0.0, q.len);
  }
  if (std::abs(geometry::distance(p, q.c) - q.r) > kOnExact) return std::nullopt;
  const double a0 = q.a0;
  const double a = std::atan2(p.y - q.c.y, p.x - q.c.x);
  double delta = (q.sweep >= 0 ? a - a0 : a0 - a);
  delta -= 2 * kPi * std::floor(delta / (2 * kPi));  // [0, 2 pi)
  const double slack = kOnExact / q.r;
  const double total = std::abs(q.sweep);
  if (delta <= total + slack) return std::min(delta, total) * q.r;
  if (delta >= 2 * kPi - slack) return 0.0;
  return std::nullopt;
}

// The primitives by a grid of their boxes: a move's first vertex is tried only against the
// primitives whose box may hold it, in the primitives' order (trying all of them for every
// move was most of the G-code writer: wavy at 10^5, thousands of each).
class PrimGrid {
 public:
  explicit PrimGrid(const std::vector<Prim>& prims) : prims_(prims) {
    for (const Prim& q : prims) {
      if (!finite(q)) continue;
      x0_ = std::min(x0_, q.xmin), y0_ = std::min(y0_, q.ymin);
      x1_ = std::max(x1_, q.xmax), y1_ = std::max(y1_, q.ymax);
    }
    if (prims.empty()) return;
    n_ = std::max<size_t>(1, static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(prims.size())))));
    cells_.resize(n_ * n_);
    for (size_t k = 0; k < prims.size(); ++k) {
      const Prim& q = prims[k];
      if (!finite(q)) {
        wide_.push_back(k);
        continue;
      }
      const size_t i0 = cell(q.xmin, x0_, x1_), i1 = cell(q.xmax, x0_, x1_);
      const size_t j0 = cell(q.ymin, y0_, y1_), j1 = cell(q.ymax, y0_, y1_);
      if ((i1 - i0 + 1) * (j1 - j0 + 1) > kWideCells) {
        wide_.push_back(k);
        continue;
      }
      for (size_t j = j0; j <= j1; ++j)
        for (size_t i = i0; i <= i1; ++i) cells_[j * n_ + i].push_back(k);
    }
  }

  // Calls f on every primitive whose box holds p (and a few more), in order, until f says yes.
  template <typename F>
  bool any(Point p, F f) const {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {  // no box excludes it: try every one
      for (const Prim& q : prims_)
        if (f(q)) return true;
      return false;
    }
    static const std::vector<size_t> kNone;
    const bool in = !cells_.empty() && p.x >= x0_ && p.x <= x1_ && p.y >= y0_ && p.y <= y1_;
    const std::vector<size_t>& mine = in ? cells_[cell(p.y, y0_, y1_) * n_ + cell(p.x, x0_, x1_)] : kNone;
    size_t a = 0, b = 0;  // merge the cell's list with the wide ones, both ascending
    while (a < mine.size() || b < wide_.size()) {
      const bool take_a = b == wide_.size() || (a < mine.size() && mine[a] < wide_[b]);
      if (f(prims_[take_a ? mine[a++] : wide_[b++]])) return true;
    }
    return false;
  }

 private:
  static constexpr size_t kWideCells = 64;  // a box over more cells is tried for every point
  static bool finite(const Prim& q) {
    return std::isfinite(q.xmin) && std::isfinite(q.ymin) && std::isfinite(q.xmax) && std::isfinite(q.ymax);
  }
  // Monotone in v, so a box's first and last cells enclose the cell of every point it holds.
  size_t cell(double v, double lo, double hi) const {
    const double f = hi > lo ? (v - lo) / (hi - lo) * static_cast<double>(n_) : 0.0;
    return static_cast<size_t>(std::clamp(std::floor(f), 0.0, static_cast<double>(n_ - 1)));
  }

  const std::vector<Prim>& prims_;
  double x0_ = 1e300, y0_ = 1e300, x1_ = -1e300, y1_ = -1e300;
  size_t n_ = 0;
  std::vector<std::vector<size_t>> cells_;
  std::vector<size_t> wide_;
};

struct Move {
  bool arc = false;
  size_t v0 = 0, v1 = 0;  // vertex indices
  Point c;
  bool ccw = false;
  double sweep = 0.0;  // |angle| for arcs
  double len = 0.0;
};

class Fitter {
 public:
  Fitter(const std::vector<Vertex>& v, const std::vector<Prim>& prims, double tol)
      : v_(v), grid_(prims), tol_(tol) {}

  // Moves covering vertices first..last (one run) in order, each ending at the next stop
  // at the latest.
  std::vector<Move> cover(size_t first, size_t last, bool fit) const {
    std::vector<Move> out;
    size_t i = first;
    while (i < last) {
      size_t limit = i + 1;
      while (limit < last && !v_[limit].stop) ++limit;
      Move m;
      if (exact(i, limit, m) || (fit && fitted(i, limit, m))) {
        out.push_back(m);
        i = m.v1;
        continue;
      }
      m.arc = false;
      m.v0 = i;
      m.v1 = i + 1;
      m.len = geometry::distance(p(i), p(i + 1));
      out.push_back(m);
      ++i;
    }
    return out;
  }

 private:
  Point p(size_t i) const { return v_[i].pose.p; }

  // The longest stretch from i lying on one exact line or arc, travelled one way.
  bool exact(size_t i, size_t last, Move& m) const {
    return grid_.any(p(i), [&](const Prim& q) { return exact_on(q, i, last, m); });
  }
  bool exact_on(const Prim& q, size_t i, size_t last, Move& m) const {
    const auto u0 = param_on(q, p(i));
    if (!u0) return false;
    const auto u1 = param_on(q, p(i + 1));
    if (!u1 || *u1 == *u0 || !consistent(q, *u0, *u1, i)) return false;
    const double sigma = *u1 > *u0 ? 1.0 : -1.0;
    size_t j = i + 1;
    double uj = *u1;
    while (j < last) {
      const auto un = param_on(q, p(j + 1));
      if (!un || (*un - uj) * sigma <= 0 || !consistent(q, uj, *un, j)) break;
      uj = *un;
      ++j;
    }
    m.v0 = i;
    m.v1 = j;
    m.arc = q.arc;
    m.len = std::abs(uj - *u0);
    if (q.arc) {
      m.c = q.c;
      m.sweep = m.len / q.r;
      m.ccw = (q.sweep > 0) == (sigma > 0);
    }
    return true;
  }

  // The chord between vertices k and k+1 spans the primitive between u0 and u1 (not the
  // long way round a circle).
  bool consistent(const Prim& q, double u0, double u1, size_t k) const {
    const double du = std::abs(u1 - u0);
    const double chord = q.arc ? 2 * q.r * std::sin(std::min(du / (2 * q.r), 0.5 * kPi)) : du;
    return std::abs(chord - geometry::distance(p(k), p(k + 1))) <= 10 * kOnExact && (!q.arc || du / q.r < kPi);
  }

  // A line or an arc through vertices i..j within the tolerance: the longer one wins.
  bool fitted(size_t i, size_t last, Move& m) const {
    const size_t cap = std::min(last, i + kMaxFitVertices);
    size_t line_j = i + 1;
    for (size_t j = i + 2; j <= cap && line_fits(i, j); ++j) line_j = j;
    size_t arc_j = i + 1;
    Move best_arc;
    for (size_t j = i + 2; j <= cap; ++j) {
      Move a;
      if (!arc_fits(i, j, a)) break;
      arc_j = j;
      best_arc = a;
    }
    if (arc_j > line_j) {
      m = best_arc;
      return true;
    }
    if (line_j > i + 1) {
      m.arc = false;
      m.v0 = i;
      m.v1 = line_j;
      m.len = geometry::distance(p(i), p(line_j));
      return true;
    }
    return false;
  }

  bool line_fits(size_t i, size_t j) const {
    const Point a = p(i), d = p(j) - a;
    const double len = geometry::norm(d);
    if (len <= 0) return false;
    const Point t = (1.0 / len) * d;
    double prev = 0.0;
    for (size_t k = i + 1; k < j; ++k) {
      const Point e = p(k) - a;
      const double along = geometry::dot(e, t);
      if (std::abs(geometry::cross(t, e)) > tol_ || along < prev || along > len) return false;
      prev = along;
    }
    return true;
  }

  // Least-squares circle (algebraic fit, shifted to vertex i for conditioning), then an
  // exact check: every vertex within tol of the circle and every chord's arc within tol
  // of the chord (sagitta plus the vertices' own error), turning one way by < pi.
  bool arc_fits(size_t i, size_t j, Move& m) const {
    const Point o = p(i);
    double sxx = 0, sxy = 0, syy = 0, sx = 0, sy = 0, sz = 0, sxz = 0, syz = 0;
    const double n = static_cast<double>(j - i + 1);
    for (size_t k = i; k <= j; ++k) {
      const Point q = p(k) - o;
      const double z = q.x * q.x + q.y * q.y;
      sxx += q.x * q.x;
      sxy += q.x * q.y;
      syy += q.y * q.y;
      sx += q.x;
      sy += q.y;
      sz += z;
      sxz += q.x * z;
      syz += q.y * z;
    }
    // [sxx sxy sx; sxy syy sy; sx sy n] [D E F]' = -[sxz syz sz]'
    const double a11 = sxx, a12 = sxy, a13 = sx, a22 = syy, a23 = sy, a33 = n;
    const double b1 = -sxz, b2 = -syz, b3 = -sz;
    const double det = a11 * (a22 * a33 - a23 * a23) - a12 * (a12 * a33 - a23 * a13) + a13 * (a12 * a23 - a22 * a13);
    if (!(std::abs(det) > 1e-12)) return false;
    const double dD = b1 * (a22 * a33 - a23 * a23) - a12 * (b2 * a33 - a23 * b3) + a13 * (b2 * a23 - a22 * b3);
    const double dE = a11 * (b2 * a33 - a23 * b3) - b1 * (a12 * a33 - a23 * a13) + a13 * (a12 * b3 - b2 * a13);
    const double dF = a11 * (a22 * b3 - b2 * a23) - a12 * (a12 * b3 - b2 * a13) + b1 * (a12 * a23 - a22 * a13);
    const double D = dD / det, E = dE / det, F = dF / det;
    Point c{o.x - 0.5 * D, o.y - 0.5 * E};
    if (!(0.25 * (D * D + E * E) - F > 0)) return false;
    // The program's arc passes through both end vertices: move the centre onto their
    // bisector, and judge that circle.
    const Point mid = 0.5 * (p(i) + p(j)), chord = p(j) - p(i);
    const double clen = geometry::norm(chord);
    if (!(clen > 0)) return false;
    const Point nrm{-chord.y / clen, chord.x / clen};
    c = mid + geometry::dot(c - mid, nrm) * nrm;
    const double r = geometry::distance(p(i), c);
    // Small circles stay lines: LinuxCNC wants the radii at both ends within 0.1 % (or
    // 0.005 mm), and fitted ends may each be off by the tolerance.
    if (r > 1e5 || r < 2000 * tol_) return false;
    double sweep = 0.0, turn_sign = 0.0;
    double e_prev = std::abs(geometry::distance(p(i), c) - r);
    if (e_prev > tol_) return false;
    for (size_t k = i; k < j; ++k) {
      const Point a = p(k) - c, b = p(k + 1) - c;
      const double d = std::atan2(geometry::cross(a, b), geometry::dot(a, b));
      if (d == 0 || (turn_sign != 0 && d * turn_sign < 0)) return false;
      turn_sign = d > 0 ? 1.0 : -1.0;
      sweep += d;
      const double e = std::abs(geometry::norm(b) - r);
      const double half = std::min(r, 0.5 * geometry::distance(p(k), p(k + 1)));
      const double sagitta = r - std::sqrt(r * r - half * half);
      if (e > tol_ || sagitta + std::max(e, e_prev) > tol_) return false;
      e_prev = e;
    }
    if (std::abs(sweep) >= kPi) return false;
    m.arc = true;
    m.v0 = i;
    m.v1 = j;
    m.c = c;
    m.ccw = sweep > 0;
    m.sweep = std::abs(sweep);
    m.len = r * m.sweep;
    return true;
  }

  const std::vector<Vertex>& v_;
  PrimGrid grid_;
  double tol_;
};

std::string num(double v, int decimals = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  // No "-0.0000": print what rounds to zero as zero.
  if (buf[0] == '-' && std::string_view(buf + 1).find_first_not_of("0.") == std::string_view::npos)
    std::snprintf(buf, sizeof buf, "%.*f", decimals, 0.0);
  return buf;
}

double rounded(double v) { return std::round(v * 1e4) / 1e4; }

// Comments may not hold parentheses; keep them printable ASCII.
std::string comment_text(std::string s) {
  for (char& ch : s) {
    if (ch == '(') ch = '[';
    else if (ch == ')') ch = ']';
    else if (static_cast<unsigned char>(ch) < 32 || static_cast<unsigned char>(ch) > 126) ch = '?';
  }
  return s;
}

const char* kind_name(planner::MoveKind k) {
  switch (k) {
    case planner::MoveKind::O: return "O: follows the curve";
    case planner::MoveKind::C: return "C: lines between the points, Dubins loops in waste";
    case planner::MoveKind::I: return "I: in from the closure";
    case planner::MoveKind::S: return "S: branch to the point";
    case planner::MoveKind::Link: return "link";
  }
  return "?";
}

class Writer {
 public:
  Writer(const planner::Plan& plan, const formats::Trajectory& traj, const GcodeOptions& opt)
      : plan_(plan), traj_(traj), opt_(opt) {}

  std::string run() {
    collect();
    match_rows();
    header();
    const Fitter fitter(v_, prims_, opt_.arc_tolerance);
    bool started = false;
    for (size_t r = 0; r < spans_.size(); ++r) {
      const Span& sp = spans_[r];
      const planner::PathRun& run = plan_.path[sp.run];
      if (cut_start_[sp.first]) {
        begin_cut(run.cut, sp.first, started);
        started = true;
      }
      section_comment(r);
      for (const Move& m : fitter.cover(sp.first, sp.last, opt_.fit_arcs)) emit(m);
    }
    if (started) out_ << "M5\n";
    out_ << "M2\n";
    return out_.str();
  }

 private:
  struct Span {
    size_t run = 0;
    size_t first = 0, last = 0;  // vertex indices
  };

  // Distinct vertices in path order, headings unwrapped as in the time law; the exact
  // primitives of every run.
  void collect() {
    bool have = false;
    int cut = -1;
    for (size_t r = 0; r < plan_.path.size(); ++r) {
      const planner::PathRun& run = plan_.path[r];
      for (const planner::DubinsSegment& s : run.exact) {
        if (s.length <= 0) continue;
        Prim q;
        q.arc = s.kind != planner::SegmentKind::Straight;
        q.start = s.start;
        q.len = s.length;
        q.c = s.centre;
        q.r = s.radius;
        q.sweep = s.sweep;
        if (q.arc && !(q.r > 0)) continue;
        finish(q);
        prims_.push_back(q);
      }
      if (run.points.size() < 2) continue;
      const Pose& first = run.points.front().pose;
      Span sp;
      sp.run = r;
      if (!have || run.cut != cut || geometry::distance(first.p, v_.back().pose.p) > kSameVertex) {
        Vertex v;
        v.pose = first;
        if (have) v.pose.theta = unwrap_near(first.theta, v_.back().pose.theta);
        v_.push_back(v);
        have = true;
        cut = run.cut;
      }
      sp.first = v_.size() - 1;
      for (size_t i = 1; i < run.points.size(); ++i) {
        const Pose& q = run.points[i].pose;
        if (geometry::distance(q.p, v_.back().pose.p) < kSameVertex) continue;
        Vertex v;
        v.pose = q;
        v.pose.theta = unwrap_near(q.theta, v_.back().pose.theta);
        v_.push_back(v);
      }
      sp.last = v_.size() - 1;
      if (sp.last > sp.first) spans_.push_back(sp);
    }
    cut_start_.assign(v_.size(), false);
    for (size_t r = 0; r < spans_.size(); ++r)
      if (r == 0 || plan_.path[spans_[r].run].cut != plan_.path[spans_[r - 1].run].cut ||
          spans_[r].first != spans_[r - 1].last)
        cut_start_[spans_[r].first] = true;
  }

  // Each vertex has rows in the trajectory, in order. Among the consecutive rows at its
  // place, stopped rows are the vertex's own (arrival: the first, departure: the last);
  // else the nearest row is (a grid row may fall within the match distance of it).
  void match_rows() {
    const auto& rows = traj_.rows;
    size_t k = 0;
    for (size_t i = 0; i < v_.size(); ++i) {
      const Point p = v_[i].pose.p;
      auto dist = [&](size_t idx) { return std::hypot(rows[idx].x - p.x, rows[idx].y - p.y); };
      while (k < rows.size() && dist(k) > kRowMatch) ++k;
      if (k == rows.size())
        throw std::invalid_argument("gcode: the trajectory has no row at path vertex (" + num(p.x) + ", " + num(p.y) +
                                    "): it is not this plan's");
      size_t end = k;
      while (end + 1 < rows.size() && dist(end + 1) <= kRowMatch) ++end;
      size_t first = rows.size(), last = rows.size(), nearest = k;
      for (size_t j = k; j <= end; ++j) {
        if (rows[j].dir == 0) {
          if (first == rows.size()) first = j;
          last = j;
        }
        if (dist(j) < dist(nearest)) nearest = j;
      }
      if (first == rows.size()) first = last = nearest;
      v_[i].arrive = rows[first].t;
      v_[i].depart = rows[last].t;
      v_[i].stop = rows[first].dir == 0;
      k = last;
    }
  }

  void header() {
    const auto& m = traj_.meta;
    out_ << "(kerf " << comment_text(m.kerf_version) << " cut program for " << comment_text(m.source) << ")\n";
    if (m.source_sha256) out_ << "(source sha256 " << comment_text(*m.source_sha256) << ")\n";
    out_ << "(tool " << comment_text(opt_.tool.empty() ? m.tool.value_or("?") : opt_.tool) << ": rmin " << num(m.rmin, 3)
         << " mm, feed " << num(m.feed, 3) << " mm/s; robot "
         << comment_text(opt_.robot.empty() ? m.robot.value_or("?") : opt_.robot) << ")\n";
    out_ << "(X Y: blade point, mm. C: blade heading, degrees, unwrapped. F: from the time law, "
         << num(traj_.rows.empty() ? 0.0 : traj_.rows.back().t - traj_.rows.front().t, 3) << " s in all)\n";
    out_ << "G21 G90 G17 G94\n";
    out_ << "G91.1 (I J relative to the arc's start)\n";
    out_ << "G64 P" << num(opt_.arc_tolerance) << " (blend corners within the arc tolerance)\n";
  }

  bool pilot_at(Point p, Point& hole) const {
    for (const planner::PilotHole& h : plan_.pilot_holes)
      if (h.used && geometry::distance(h.blade, p) <= 1e-3) {
        hole = h.at;
        return true;
      }
    return false;
  }

  void begin_cut(int cut, size_t vertex, bool after_another) {
    const Vertex& v = v_[vertex];
    if (after_another) out_ << "M5\n";
    Point hole;
    const bool pilot = pilot_at(v.pose.p, hole);
    std::string at = "X";  // built up in steps: GCC 12 warns wrongly on "X" + std::string
    at += num(v.pose.p.x);
    at += " Y";
    at += num(v.pose.p.y);
    const std::string heading = num(deg(v.pose.theta));
    // People read headings in [0, 360); C stays unwrapped.
    const double turned = deg(v.pose.theta) - 360.0 * std::floor(deg(v.pose.theta) / 360.0);
    out_ << "(CUT " << cut << " starts at " << at << ", heading " << num(turned, 1) << " deg = C" << heading
         << (pilot ? ", from a pilot hole" : "") << ")\n";
    // The hole's centre; the blade goes in there or, for a hole touching the curve, at its rim.
    std::string centre = "X";
    centre += num(hole.x);
    centre += " Y";
    centre += num(hole.y);
    const bool at_rim = pilot && geometry::distance(hole, v.pose.p) > 1e-3;
    if (pilot && opt_.drills) {
      // G81 goes to the hole by itself; a G0 there only when the blade goes in at the centre.
      if (!at_rim) out_ << "G0 " << centre << " (travel over the material, blade lifted)\n";
      out_ << "(PILOT HOLE at " << centre << ": drilled by the machine)\n";
      out_ << "G81 " << centre << " Z" << num(-opt_.drill_depth) << " R" << num(opt_.drill_retract) << " F"
           << num(opt_.drill_feed, 1) << "\n";
      out_ << "G80\n";
      if (at_rim) out_ << "G0 " << at << " (to the rim where the hole touches the curve)\n";
      out_ << "G0 Z0.0000\n";
      out_ << "G0 C" << heading << " (blade in the hole)\n";
    } else if (pilot) {
      out_ << "(PILOT HOLE at " << centre << ": drill it, put the blade in it"
           << (at_rim ? " at " + at + " where it touches the curve" : std::string()) << " with heading "
           << num(turned, 1) << " deg, then resume)\n";
      out_ << "M0\n";
      out_ << "G0 " << at << " C" << heading << "\n";
    } else if (after_another && !opt_.can_lift) {
      out_ << "(PLACE the blade at " << at << " with heading " << num(turned, 1) << " deg, then resume)\n";
      out_ << "M0\n";
      out_ << "G0 " << at << " C" << heading << "\n";
    } else {
      out_ << "G0 " << at << " C" << heading << (after_another ? " (blade lifted)" : "") << "\n";
    }
    out_ << "M3\n";
    pos_ = {rounded(v.pose.p.x), rounded(v.pose.p.y)};
  }

  void section_comment(size_t r) {
    const planner::PathRun& run = plan_.path[spans_[r].run];
    const bool rev = run.direction < 0;
    if (run.kind == planner::MoveKind::Link) {
      // The sections on either side name the link.
      int from = -1, to = -1;
      for (size_t k = r; k-- > 0;)
        if (plan_.path[spans_[k].run].kind != planner::MoveKind::Link) {
          from = plan_.path[spans_[k].run].section;
          break;
        }
      for (size_t k = r + 1; k < spans_.size(); ++k)
        if (plan_.path[spans_[k].run].kind != planner::MoveKind::Link) {
          to = plan_.path[spans_[k].run].section;
          break;
        }
      std::string kind = "link";
      for (const planner::Link& l : plan_.links)
        if (l.from_section == from && l.to_section == to) kind = std::string(planner::to_string(l.kind)) + " link";
      out_ << "(LINK: " << comment_text(kind) << ", from section " << from << " to section " << to
           << (rev ? ", reverse: back along the kerf, heading kept" : "") << ")\n";
      return;
    }
    out_ << "(SECTION " << run.section << " type " << kind_name(run.kind)
         << (rev ? "; reverse: back along the kerf, heading kept" : "; forward") << ")\n";
  }

  static double deg(double rad) { return rad * 180.0 / kPi; }

  // Every stop of the trajectory inside a cut is a G4, so the machine stops there too.
  void dwell_at(size_t vertex) {
    if (!v_[vertex].stop || cut_start_[vertex]) return;
    const double d = v_[vertex].depart - v_[vertex].arrive;
    out_ << "G4 P" << num(d >= kMinDwell ? d : 0.0, 3) << "\n";
  }

  void emit(const Move& m) {
    dwell_at(m.v0);
    const Vertex &a = v_[m.v0], &b = v_[m.v1];
    const double time = b.arrive - a.depart;
    const double f = time > 0 ? 60.0 * m.len / time : 60.0 * traj_.meta.feed;
    if (!m.arc) {
      const Point e{rounded(b.pose.p.x), rounded(b.pose.p.y)};
      if (e == pos_) return;
      out_ << "G1 X" << num(e.x) << " Y" << num(e.y) << " C" << num(deg(b.pose.theta)) << " F" << num(f, 3) << "\n";
      pos_ = e;
      return;
    }
    // Parts ending at path vertices, each turning by at most max_arc_sweep, so that each
    // part's end has its row (and time) in the trajectory. C follows the heading linearly.
    const Point ra = a.pose.p - m.c;
    const double r = geometry::norm(ra);
    size_t ps = m.v0;
    double turned = 0.0;  // from ps to the vertex before k
    for (size_t k = m.v0 + 1; k <= m.v1; ++k) {
      const Point u = v_[k - 1].pose.p - m.c, w = v_[k].pose.p - m.c;
      const double step = std::abs(std::atan2(geometry::cross(u, w), geometry::dot(u, w)));
      if (k - 1 > ps && turned + step > opt_.max_arc_sweep) {
        arc_part(m, ps, k - 1, r * turned);
        ps = k - 1;
        turned = 0.0;
      }
      turned += step;
    }
    arc_part(m, ps, m.v1, r * turned);
  }

  void arc_part(const Move& m, size_t from, size_t to, double len) {
    const Vertex &a = v_[from], &b = v_[to];
    const double time = b.arrive - a.depart;
    const double f = time > 0 ? 60.0 * len / time : 60.0 * traj_.meta.feed;
    const Point e{rounded(b.pose.p.x), rounded(b.pose.p.y)};
    if (e == pos_) return;
    out_ << (m.ccw ? "G3" : "G2") << " X" << num(e.x) << " Y" << num(e.y) << " I" << num(m.c.x - pos_.x) << " J"
         << num(m.c.y - pos_.y) << " C" << num(deg(b.pose.theta)) << " F" << num(f, 3) << "\n";
    pos_ = e;
  }

  const planner::Plan& plan_;
  const formats::Trajectory& traj_;
  const GcodeOptions& opt_;
  std::vector<Vertex> v_;
  std::vector<Prim> prims_;
  std::vector<Span> spans_;
  std::vector<bool> cut_start_;
  std::ostringstream out_;
  Point pos_;  // where the program is, as written (rounded)
};

}  // namespace

std::string gcode_program(const planner::Plan& plan, const formats::Trajectory& trajectory,
                          const GcodeOptions& options) {
  if (!(options.arc_tolerance > 0) || !std::isfinite(options.arc_tolerance))
    throw std::invalid_argument("gcode: arc_tolerance must be positive");
  if (!(options.max_arc_sweep > 0) || !(options.max_arc_sweep <= kPi))
    throw std::invalid_argument("gcode: max_arc_sweep must be in (0, pi]");
  if (!(options.drill_depth > 0) || !(options.drill_retract >= 0) || !(options.drill_feed > 0))
    throw std::invalid_argument("gcode: drill depth and feed must be positive, retract >= 0");
  return Writer(plan, trajectory, options).run();
}

}  // namespace kerf::exporters
