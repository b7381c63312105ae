#include "check/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "check/segment_grid.hpp"
#include "geometry/offset.hpp"
#include "geometry/ring.hpp"

namespace kerf::check {
namespace {

using detail::Segment;
using detail::SegmentGrid;
using detail::SegmentHit;
using geometry::Point;
using formats::TrajectoryRow;

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

double wrap_pi(double a) { return a - 2.0 * kPi * std::round(a / (2.0 * kPi)); }
double deg(double rad) { return rad * 180.0 / kPi; }
Point at(const TrajectoryRow& r) { return {r.x, r.y}; }
Point lerp(Point a, Point b, double f) { return a + f * (b - a); }

template <class... A>
std::string fmt(const char* f, A... a) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

// "1/98.2 mm" for a measured curvature, "1/127 mm" for a limit.
std::string per_mm(double kappa, bool limit = false) {
  if (kappa <= 0.0) return "0";
  return fmt(limit ? "1/%g mm" : "1/%.1f mm", 1.0 / kappa);
}

// Collects violations, merging consecutive rows of one kind into one run with its worst.
class Recorder {
 public:
  Recorder(CheckReport& report, size_t max_per_kind) : rep_(report), max_(max_per_kind) {}

  template <class Message>
  void add(ViolationKind k, long row, double t, Point p, double amount, double limit, Message&& message) {
    const size_t ki = static_cast<size_t>(k);
    ++rep_.counts[ki];
    std::optional<Violation>& run = open_[ki];
    if (run && row >= 0 && row <= run->last_row + 1) {
      run->first_row = std::min(run->first_row, row);
      run->last_row = std::max(run->last_row, row);
      ++run->samples;
      if (amount > run->amount) set_worst(*run, row, t, p, amount, limit, message());
      return;
    }
    flush(ki);
    Violation v;
    v.kind = k;
    v.first_row = v.last_row = row;
    set_worst(v, row, t, p, amount, limit, message());
    run = std::move(v);
  }
  // The worst amount of the open run of kind k if a violation at `row` would join it.
  double open_amount(ViolationKind k, long row) const {
    const std::optional<Violation>& run = open_[static_cast<size_t>(k)];
    return run && row >= 0 && row <= run->last_row + 1 ? run->amount : -kInf;
  }
  // A violation that is its own run (coverage stretches).
  void add_whole(Violation v, size_t samples) {
    const size_t ki = static_cast<size_t>(v.kind);
    rep_.counts[ki] += samples;
    if (stored_[ki] < max_) {
      ++stored_[ki];
      rep_.violations.push_back(std::move(v));
    }
  }
  void finish() {
    for (size_t k = 0; k < kViolationKindCount; ++k) flush(k);
    std::stable_sort(rep_.violations.begin(), rep_.violations.end(), [](const Violation& a, const Violation& b) {
      return a.kind != b.kind ? a.kind < b.kind : a.first_row < b.first_row;
    });
  }

 private:
  static void set_worst(Violation& v, long row, double t, Point p, double amount, double limit, std::string msg) {
    v.row = row;
    v.t = t;
    v.x = p.x;
    v.y = p.y;
    v.amount = amount;
    v.limit = limit;
    v.message = std::move(msg);
  }
  void flush(size_t k) {
    if (!open_[k]) return;
    if (stored_[k] < max_) {
      ++stored_[k];
      rep_.violations.push_back(std::move(*open_[k]));
    }
    open_[k].reset();
  }

  CheckReport& rep_;
  size_t max_;
  std::array<std::optional<Violation>, kViolationKindCount> open_;
  std::array<size_t, kViolationKindCount> stored_{};
};

// What the checks need to know about the move from row i to row i + 1.
struct Step {
  Point chord;
  double length = 0.0;
  double dtheta = 0.0;  // with a 2 pi jump removed
  int sigma = 0;        // +1 forward, -1 reverse, 0 no motion
  bool lifted = false;  // cut index changes: the blade leaves the material here
  bool still = false;
};

// Material: inside an odd number of loops (outer boundaries are even depth, holes odd).
class Material {
 public:
  explicit Material(const geometry::Outline& o) {
    std::vector<Segment> segs;
    double total = 0.0;
    for (const geometry::Loop& l : o.loops) {
      const size_t n = l.points.size(), first = segs.size();
      for (size_t i = 0; i < n; ++i) {
        segs.push_back({l.points[i], l.points[(i + 1) % n]});
        prev_.push_back(i == 0 ? first + n - 1 : first + i - 1);
        next_.push_back(i + 1 == n ? first : first + i + 1);
        total += geometry::distance(segs.back().a, segs.back().b);
      }
      box_.add(geometry::bounding_box(l.points));
    }
    const double mean = segs.empty() ? 1.0 : total / static_cast<double>(segs.size());
    grid_ = SegmentGrid(segs, std::max(2.0 * mean, 0.2));
    // Horizontal bands for the even-odd ray test; an edge is listed in every band it meets.
    const size_t n = segs.size();
    nbands_ = std::clamp<size_t>(n / 4, 1, 1 << 16);
    band_h_ = std::max(box_.height(), 1e-9) / static_cast<double>(nbands_);
    band_start_.assign(nbands_ + 1, 0);
    auto bands_of = [&](const Segment& s, auto&& emit) {
      const size_t b0 = band(std::min(s.a.y, s.b.y)), b1 = band(std::max(s.a.y, s.b.y));
      for (size_t b = b0; b <= b1; ++b) emit(b);
    };
    for (const Segment& s : segs) bands_of(s, [&](size_t b) { ++band_start_[b + 1]; });
    for (size_t b = 0; b < nbands_; ++b) band_start_[b + 1] += band_start_[b];
    band_items_.resize(band_start_.back());
    std::vector<size_t> fill(band_start_.begin(), band_start_.end() - 1);
    for (size_t k = 0; k < n; ++k) bands_of(segs[k], [&](size_t b) { band_items_[fill[b]++] = k; });
  }

  const SegmentGrid& grid() const { return grid_; }
  bool empty() const { return grid_.empty(); }

  // Even-odd ray test to +x (boundary points may go either way).
  bool inside_by_ray(Point p) const {
    if (grid_.empty() || !box_.contains(p)) return false;
    const size_t b = band(p.y);
    bool in = false;
    for (size_t k = band_start_[b]; k < band_start_[b + 1]; ++k) {
      const Segment& s = grid_.segments()[band_items_[k]];
      if ((s.a.y > p.y) != (s.b.y > p.y)) {
        const double x = s.a.x + (p.y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y);
        if (p.x < x) in = !in;
      }
    }
    return in;
  }

  // Which side of the boundary q is on, given its nearest boundary point: the open segment
  // from q to that point meets no boundary, so the side is that of the boundary's local
  // wedge there (material lies left of every loop).
  bool inside_by_nearest(Point q, const SegmentHit& h) const {
    const Segment& s = grid_.segments()[h.index];
    const Point d = s.b - s.a;
    if (h.u > 0.0 && h.u < 1.0) return geometry::cross(d, q - s.a) > 0.0;
    const bool at_a = h.u <= 0.0;
    const Point v = at_a ? s.a : s.b;
    const Segment& in = at_a ? grid_.segments()[prev_[h.index]] : s;
    const Segment& out = at_a ? s : grid_.segments()[next_[h.index]];
    const Point din = in.b - in.a, dout = out.b - out.a;
    const double turn = geometry::cross(din, dout);
    const bool left_in = geometry::cross(din, q - v) > 0.0, left_out = geometry::cross(dout, q - v) > 0.0;
    if (turn > 0.0) return left_in && left_out;  // convex corner: the wedge is an intersection
    if (turn < 0.0) return left_in || left_out;  // reflex corner: a union
    return left_out;
  }

  // Distance from q to the boundary, searching out to `cap`; cap if nothing nearer.
  double distance_up_to(Point q, double from, double cap) const {
    for (double r = std::max(from, grid_.cell()); ; r *= 2.0) {
      const double rr = std::min(r, cap);
      if (auto h = grid_.nearest(q, rr)) return h->distance;
      if (rr >= cap) return cap;
    }
  }

 private:
  size_t band(double y) const {
    const double b = std::floor((y - box_.ymin) / band_h_);
    return static_cast<size_t>(std::clamp(b, 0.0, static_cast<double>(nbands_ - 1)));
  }

  SegmentGrid grid_;
  std::vector<size_t> prev_, next_;
  geometry::BBox box_;
  size_t nbands_ = 1;
  double band_h_ = 1.0;
  std::vector<size_t> band_start_, band_items_;
};

class Checker {
 public:
  Checker(const formats::Trajectory& tr, const geometry::Outline& target,
          const std::vector<geometry::Polyline>& unreachable, const CheckOptions& opt)
      : rows_(tr.rows), target_(target), unreachable_(unreachable), opt_(opt), tol_(opt.tol),
        rec_(rep_, opt.max_per_kind) {
    const formats::TrajectoryMeta& m = tr.meta;
    rep_.rmin = opt.rmin.value_or(m.rmin);
    rep_.kerf = opt.kerf.value_or(m.kerf);
    rep_.feed = opt.feed.value_or(m.feed);
    rep_.accel = opt.accel ? opt.accel : m.accel;
    rep_.wheel_base = opt.wheel_base ? opt.wheel_base : m.wheel_base;
    rep_.wheel_max = opt.wheel_max ? opt.wheel_max : m.wheel_max;
    rep_.unreachable_polylines = unreachable.size();
    if (!(rep_.rmin > 0.0) || !std::isfinite(rep_.rmin)) throw std::invalid_argument("check: Rmin must be positive");
    if (!(rep_.kerf >= 0.0) || !std::isfinite(rep_.kerf)) throw std::invalid_argument("check: the kerf must be >= 0");
    if (!(rep_.feed > 0.0) || !std::isfinite(rep_.feed)) throw std::invalid_argument("check: feed must be positive");
    if (rep_.accel && !(*rep_.accel > 0.0)) throw std::invalid_argument("check: accel must be positive");
    if (rep_.wheel_base && !(*rep_.wheel_base > 0.0)) throw std::invalid_argument("check: wheel_base must be positive");
    if (rep_.wheel_max && !(*rep_.wheel_max > 0.0)) throw std::invalid_argument("check: wheel_max must be positive");
    kmax_ = 1.0 / rep_.rmin;
    rep_.rows = rows_.size();
  }

  CheckReport run() {
    steps();
    motion_and_curvature();
    reverse();
    part();
    coverage();
    limits();
    rec_.finish();
    return std::move(rep_);
  }

 private:
  void steps() {
    const size_t n = rows_.size();
    steps_.resize(n > 0 ? n - 1 : 0);
    for (size_t i = 0; i + 1 < n; ++i) {
      const TrajectoryRow &a = rows_[i], &b = rows_[i + 1];
      Step& s = steps_[i];
      s.chord = at(b) - at(a);
      s.length = geometry::norm(s.chord);
      s.lifted = a.cut != b.cut;
      s.still = s.length <= tol_.still_distance;
      s.dtheta = b.theta - a.theta;
      const double unwrapped = wrap_pi(s.dtheta);
      if (std::abs(s.dtheta) > kPi && std::abs(unwrapped) <= 0.5 * kPi) s.dtheta = unwrapped;  // a 2 pi jump
      const double vs = tol_.speed_resolution;
      const bool fwd = a.v > vs || b.v > vs, rev = a.v < -vs || b.v < -vs;
      if (s.lifted) {
        s.sigma = 0;
      } else if (fwd != rev) {
        s.sigma = fwd ? 1 : -1;
      } else if (fwd && rev) {
        s.sigma = a.v + b.v >= 0.0 ? 1 : -1;
      } else if (!s.still) {
        // Moving between two stopped rows: the chord says which way.
        const double th = a.theta + 0.5 * s.dtheta;
        s.sigma = geometry::dot(s.chord, Point{std::cos(th), std::sin(th)}) >= 0.0 ? 1 : -1;
      }
      if (s.lifted) {
        rep_.length_lifted += s.length;
      } else if (s.sigma > 0) {
        rep_.length_forward += s.length;
      } else if (s.sigma < 0) {
        rep_.length_reverse += s.length;
      }
    }
    if (n > 0) rep_.duration = rows_.back().t - rows_.front().t;
  }

  // (1) heading, pivots, 2 pi jumps; (2) curvature.
  void motion_and_curvature() {
    const double kallow = kmax_ * (1.0 + tol_.curvature_relative);
    for (size_t i = 0; i < steps_.size(); ++i) {
      const Step& s = steps_[i];
      const TrajectoryRow& a = rows_[i];
      const long row = static_cast<long>(i);
      const double raw = rows_[i + 1].theta - a.theta;
      if (raw != s.dtheta) {
        rec_.add(ViolationKind::ThetaJump, row + 1, rows_[i + 1].t, at(rows_[i + 1]), std::abs(raw), kPi, [&] {
          return fmt("theta jumps by %.4f rad (%+.0f x 2 pi) between rows: not unwrapped", raw,
                     std::round(raw / (2 * kPi)));
        });
      }
      if (s.lifted) continue;
      ++rep_.checked[static_cast<size_t>(Check::Motion)];
      const double turn = std::abs(s.dtheta);
      if (s.still) {
        if (turn > tol_.angle_resolution + kallow * (s.length + tol_.position_resolution))
          rec_.add(ViolationKind::Pivot, row, a.t, at(a), turn, 0.0, [&] {
            return fmt("turns %.2f deg (%.4f rad) without moving (%.6f mm): a blade cannot pivot", deg(turn), turn,
                       s.length);
          });
        continue;
      }
      // Heading: the chord against the mean heading (or its opposite when reversing).
      const double th = a.theta + 0.5 * s.dtheta;
      Point u{std::cos(th), std::sin(th)};
      if (s.sigma < 0) u = -1.0 * u;
      // A path with |curvature| <= K bends away from its chord by at most K L^2 / 4 against
      // the mean of its end headings (an S of two half arcs), and, staying within h of the
      // chord, keeps its heading within sqrt(4 K h) of it; plus h itself.
      const double along = geometry::dot(s.chord, u), lateral = std::abs(geometry::cross(u, s.chord));
      const double bend = std::min(kallow * s.length * s.length / 4.0,
                                   s.length * std::sqrt(4.0 * kallow * tol_.heading_lateral));
      const double lim = tol_.heading_lateral + bend + tol_.position_resolution;
      if (lateral > lim || along < -lim) {
        const double off = std::atan2(lateral, along);
        rec_.add(ViolationKind::Heading, row, a.t, at(a), off, std::asin(std::min(1.0, lim / s.length)), [&] {
          return fmt("%s %.2f deg off its heading%s (%.3f mm sideways over %.3f mm; limit %.3f mm)",
                     s.sigma < 0 ? "reverses" : "moves", deg(off), s.sigma < 0 ? " + 180" : "", lateral, s.length,
                     lim);
        });
      }
      if (s.sigma > 0) {
        ++rep_.checked[static_cast<size_t>(Check::Curvature)];
        const double k = 2.0 * std::sin(0.5 * std::min(turn, kPi)) / s.length;
        const double allowed = (kallow * (s.length + tol_.position_resolution) + tol_.angle_resolution) / s.length;
        if (k > allowed)
          rec_.add(ViolationKind::Curvature, row, a.t, at(a), k, kmax_, [&] {
            return "curvature " + per_mm(k) + " > " + per_mm(kmax_, true) + fmt(" (turns %.2f deg over %.3f mm)", deg(turn), s.length);
          });
      }
    }
    for (size_t i = 0; i < rows_.size(); ++i) {
      ++rep_.checked[static_cast<size_t>(Check::Curvature)];
      const double k = std::abs(rows_[i].kappa);
      if (k > kallow + 1e-9)
        rec_.add(ViolationKind::KappaColumn, static_cast<long>(i), rows_[i].t, at(rows_[i]), k, kmax_,
                 [&] { return "kappa column " + per_mm(k) + " > " + per_mm(kmax_, true); });
    }
  }

  // (3) Reverse samples on earlier forward kerf, with the heading cut there.
  void reverse() {
    std::vector<Segment> kerf;
    std::vector<size_t> owner;
    double total = 0.0;
    for (size_t i = 0; i < steps_.size(); ++i) {
      if (steps_[i].sigma <= 0 || steps_[i].still) continue;
      kerf.push_back({at(rows_[i]), at(rows_[i + 1])});
      owner.push_back(i);
      total += steps_[i].length;
    }
    bool any_reverse = false;
    for (const Step& s : steps_) any_reverse |= s.sigma < 0;
    if (!any_reverse) return;
    const SegmentGrid grid(kerf, std::max(total / static_cast<double>(std::max<size_t>(kerf.size(), 1)), 0.5));
    const double rd = tol_.reverse_distance + tol_.position_resolution;
    const double kallow = kmax_ * (1.0 + tol_.curvature_relative);
    for (size_t i = 0; i < steps_.size(); ++i) {
      const Step& s = steps_[i];
      if (s.sigma >= 0) continue;
      const TrajectoryRow &a = rows_[i], &b = rows_[i + 1];
      const size_t m = std::max<size_t>(1, static_cast<size_t>(std::ceil(s.length / tol_.reverse_step)));
      const bool from_start = i == 0 || steps_[i - 1].sigma >= 0 || steps_[i - 1].lifted;
      for (size_t j = from_start ? 0 : 1; j <= m; ++j) {
        const double f = static_cast<double>(j) / static_cast<double>(m);
        const Point q = lerp(at(a), at(b), f);
        const double th = a.theta + f * s.dtheta;
        const double t = a.t + f * (b.t - a.t);
        const long row = static_cast<long>(j == m ? i + 1 : i);
        ++rep_.checked[static_cast<size_t>(Check::Reverse)];
        double best_excess = kInf, best_heading = kInf;  // smallest (difference - slack), its difference
        bool near = false;
        geometry::BBox box;
        box.add(Point{q.x - rd, q.y - rd});
        box.add(Point{q.x + rd, q.y + rd});
        grid.for_each_in_box(box, [&](size_t k) {
          if (owner[k] >= i) return;  // only kerf cut before this move
          const SegmentHit h = detail::closest_on(kerf[k], q, k);
          if (h.distance > rd) return;
          near = true;
          // Headings interpolated linearly along chords of paths with |curvature| <= K are
          // off by at most K L / 4 for each chord: allow that on top of the tolerance.
          const size_t o = owner[k];
          const double kth = rows_[o].theta + h.u * steps_[o].dtheta;
          const double slack = kallow * (steps_[o].length + s.length) / 4.0;
          const double diff = std::abs(wrap_pi(th - kth));
          if (diff - slack < best_excess) {
            best_excess = diff - slack;
            best_heading = diff;
          }
        });
        if (!near) {
          double dist = kInf;
          for (double r = 1.0; r <= 64.0 && !std::isfinite(dist); r *= 4.0)
            if (auto h = grid.nearest(q, r, [&](size_t k) { return owner[k] < i; })) dist = h->distance;
          rec_.add(ViolationKind::ReverseOffKerf, row, t, q, dist, tol_.reverse_distance, [&] {
            return std::isfinite(dist)
                       ? fmt("reverses %.3f mm off the earlier forward kerf (limit %.2f mm)", dist, tol_.reverse_distance)
                       : std::string("reverses where no earlier forward kerf lies within 64 mm");
          });
        } else if (best_excess > tol_.reverse_heading) {
          rec_.add(ViolationKind::ReverseHeading, row, t, q, best_heading, tol_.reverse_heading, [&] {
            return fmt("reverses along the kerf with a heading %.2f deg off the one it was cut with (limit %.2f deg)",
                       deg(best_heading), deg(tol_.reverse_heading));
          });
        }
      }
    }
  }

  // (4) Nothing enters a part: depth into material of the path widened by half the kerf.
  void part() {
    const Material mat(target_);
    if (mat.empty()) return;
    const double e = 0.5 * rep_.kerf;
    const double tau = tol_.part_penetration - e;  // allowed signed depth of the blade's centre
    const double margin = std::abs(tau) + 0.2;
    const double cap = 20.0;  // deeper than this is reported as "at least"
    std::vector<size_t> cand;
    // Signed depth of q (positive in material) from the candidate edges, exact when the
    // nearest lies within `guarantee`; otherwise only the side is known: +inf or -guarantee.
    auto depth = [&](Point q, double guarantee) {
      std::optional<SegmentHit> best;
      for (size_t k : cand) {
        const SegmentHit h = detail::closest_on(mat.grid().segments()[k], q, k);
        if (!best || h.distance < best->distance) best = h;
      }
      if (best && best->distance <= guarantee) return mat.inside_by_nearest(q, *best) ? best->distance : -best->distance;
      return mat.inside_by_ray(q) ? kInf : -guarantee;
    };
    std::vector<char> row_done(rows_.size(), 0);
    // Depth is 1-Lipschitz: a point within D of one `known` deep inside cannot be deeper
    // than its depth + D, so the costly exact search is skipped when that cannot beat the
    // worst of the current run (a path running deep through a part stays fast).
    std::optional<std::pair<Point, double>> known;
    auto report = [&](long row, double t, Point q, double g, double from) {
      double d = g;
      if (!std::isfinite(g)) {
        const double bound = known ? known->second + geometry::distance(known->first, q) : kInf;
        if (bound + e <= rec_.open_amount(ViolationKind::EntersPart, row)) {
          d = from;
        } else {
          d = mat.distance_up_to(q, from, cap);
          known = {q, d};
        }
      }
      const double pen = d + e;
      rec_.add(ViolationKind::EntersPart, row, t, q, pen, tol_.part_penetration, [&] {
        return fmt("enters the part by %s%.3f mm (limit %.2f mm%s)", d >= cap ? "at least " : "", pen,
                   tol_.part_penetration, e > 0 ? fmt("; includes half the kerf, %.3f mm", e).c_str() : "");
      });
    };
    // One move (or a single point when a == b): bisect while the 1-Lipschitz bound on the
    // depth between two samples, (ga + gb + len) / 2, does not settle it.
    auto check_move = [&](size_t i, size_t j) {
      const TrajectoryRow &ra = rows_[i], &rb = rows_[j];
      const Point a = at(ra), b = at(rb);
      const double len = geometry::distance(a, b);
      const Point mid = lerp(a, b, 0.5);
      const double reach = len + margin;
      cand.clear();
      geometry::BBox box;
      box.add(Point{mid.x - reach, mid.y - reach});
      box.add(Point{mid.x + reach, mid.y + reach});
      mat.grid().for_each_in_box(box, [&](size_t k) {
        if (detail::closest_on(mat.grid().segments()[k], mid, k).distance <= reach) cand.push_back(k);
      });
      ++rep_.checked[static_cast<size_t>(Check::Part)];
      const double guarantee = reach - 0.5 * len;  // for every point of the move
      auto t_at = [&](double f) { return ra.t + f * (rb.t - ra.t); };
      if (cand.empty()) {
        if (mat.inside_by_ray(mid)) report(static_cast<long>(i), t_at(0.5), mid, kInf, reach);
        return;
      }
      struct Piece {
        double f0, f1, g0, g1;
      };
      std::vector<Piece> todo;
      const double ga = depth(a, guarantee), gb = depth(b, guarantee);
      double worst = -kInf, worst_f = 0.0;
      auto note = [&](double g, double f) {
        if (g > worst) {
          worst = g;
          worst_f = f;
        }
      };
      note(ga, 0.0);
      note(gb, 1.0);
      if (worst <= tau) todo.push_back({0.0, 1.0, ga, gb});
      while (!todo.empty() && worst <= tau) {
        const Piece p = todo.back();
        todo.pop_back();
        const double l = (p.f1 - p.f0) * len;
        if (0.5 * (p.g0 + p.g1 + l) <= tau || l < 0.005) continue;
        const double fm = 0.5 * (p.f0 + p.f1);
        const double gm = depth(lerp(a, b, fm), guarantee);
        note(gm, fm);
        todo.push_back({p.f0, fm, p.g0, gm});
        todo.push_back({fm, p.f1, gm, p.g1});
      }
      if (worst > tau) report(static_cast<long>(worst_f >= 1.0 ? j : i), t_at(worst_f), lerp(a, b, worst_f), worst, guarantee);
    };
    for (size_t i = 0; i < steps_.size(); ++i) {
      if (steps_[i].lifted) continue;
      check_move(i, i + 1);
      row_done[i] = row_done[i + 1] = 1;
    }
    for (size_t i = 0; i < rows_.size(); ++i)
      if (!row_done[i]) check_move(i, i);
  }

  // (5) Every sample of L within the tolerance of the path, unless reported unreachable.
  void coverage() {
    const geometry::Outline L = geometry::offset_into_waste(target_, 0.5 * rep_.kerf, opt_.chord_tol);
    std::vector<Segment> path;
    double total = 0.0;
    for (size_t i = 0; i < steps_.size(); ++i) {
      if (steps_[i].lifted) continue;
      path.push_back({at(rows_[i]), at(rows_[i + 1])});
      total += steps_[i].length;
    }
    if (rows_.size() == 1) path.push_back({at(rows_[0]), at(rows_[0])});
    const SegmentGrid pgrid(path, std::max(total / static_cast<double>(std::max<size_t>(path.size(), 1)), 0.5));
    std::vector<Segment> un;
    for (const geometry::Polyline& pl : unreachable_) {
      if (pl.size() == 1) un.push_back({pl[0], pl[0]});
      for (size_t k = 0; k + 1 < pl.size(); ++k) un.push_back({pl[k], pl[k + 1]});
    }
    const SegmentGrid ugrid(un, 1.0);
    const double cd = tol_.coverage_distance, ud = tol_.unreachable_distance;
    Coverage& c = rep_.coverage;
    double covered_reachable = 0.0;
    for (size_t li = 0; li < L.loops.size(); ++li) {
      const geometry::Polyline& ring = L.loops[li].points;
      std::vector<Point> q;
      for (size_t k = 0; k < ring.size(); ++k) {
        const Point a = ring[k], b = ring[(k + 1) % ring.size()];
        const size_t m = std::max<size_t>(1, static_cast<size_t>(std::ceil(geometry::distance(a, b) / tol_.coverage_step)));
        for (size_t j = 0; j < m; ++j) q.push_back(lerp(a, b, static_cast<double>(j) / static_cast<double>(m)));
      }
      const size_t n = q.size();
      if (n == 0) continue;
      std::vector<double> w(n);
      std::vector<char> state(n);  // 0 uncovered, 1 covered, 2 excluded (and not covered)
      for (size_t k = 0; k < n; ++k) {
        w[k] = 0.5 * (geometry::distance(q[(k + n - 1) % n], q[k]) + geometry::distance(q[k], q[(k + 1) % n]));
        const bool covered = pgrid.nearest(q[k], cd).has_value();
        const bool excluded = !ugrid.empty() && ugrid.nearest(q[k], ud).has_value();
        state[k] = covered ? 1 : excluded ? 2 : 0;
        c.target_length += w[k];
        if (covered) c.covered_length += w[k];
        if (excluded) c.excluded_length += w[k];
        if (covered && !excluded) covered_reachable += w[k];
      }
      c.samples += n;
      rep_.checked[static_cast<size_t>(Check::Coverage)] += n;
      // Uncovered stretches, cyclically: start after a sample that is not uncovered.
      size_t start = 0;
      while (start < n && state[start] == 0) ++start;
      if (start == n) {
        stretch(li, q, w, 0, n, n);
        continue;
      }
      for (size_t k = 1; k <= n; ++k) {
        const size_t idx = (start + k) % n;
        if (state[idx] != 0) continue;
        size_t len = 0;
        while (len < n && state[(idx + len) % n] == 0) ++len;
        stretch(li, q, w, idx, len, n);
        k += len;
      }
    }
    const double reachable = c.target_length - c.excluded_length;
    c.fraction = reachable > 0.0 ? covered_reachable / reachable : 1.0;
    c.fraction_of_all = c.target_length > 0.0 ? c.covered_length / c.target_length : 1.0;
  }

  void stretch(size_t loop, const std::vector<Point>& q, const std::vector<double>& w, size_t first, size_t len,
               size_t n) {
    double length = 0.0;
    for (size_t k = 0; k < len; ++k) length += w[(first + k) % n];
    const Point mid = q[(first + len / 2) % n];
    const Point from = q[first], to = q[(first + len - 1) % n];
    Coverage& c = rep_.coverage;
    ++c.uncovered_stretches;
    if (length > c.longest_uncovered) {
      c.longest_uncovered = length;
      c.longest_at = mid;
    }
    Violation v;
    v.kind = ViolationKind::Uncovered;
    v.x = mid.x;
    v.y = mid.y;
    v.amount = length;
    v.limit = 0.0;
    v.samples = len;
    v.message = fmt("%.3f mm of the target curve (loop %zu, from (%.3f, %.3f) to (%.3f, %.3f)) is farther than %.2f mm "
                    "from the path",
                    length, loop, from.x, from.y, to.x, to.y, tol_.coverage_distance);
    rec_.add_whole(std::move(v), len);
  }

  // (6) Time, speed, acceleration, wheel speeds, dir and the label columns.
  void limits() {
    const double feed = rep_.feed;
    const double vmax = feed * (1.0 + tol_.speed_relative) + tol_.speed_resolution;
    const double vs = tol_.speed_resolution;
    for (size_t i = 0; i < rows_.size(); ++i) {
      const TrajectoryRow& r = rows_[i];
      const long row = static_cast<long>(i);
      ++rep_.checked[static_cast<size_t>(Check::Limits)];
      if (std::abs(r.v) > vmax)
        rec_.add(ViolationKind::Speed, row, r.t, at(r), std::abs(r.v), feed,
                 [&] { return fmt("speed %.3f mm/s > feed %.3f mm/s", std::abs(r.v), feed); });
      if ((r.v > vs && r.dir != 1) || (r.v < -vs && r.dir != -1) || r.dir < -1 || r.dir > 1)
        rec_.add(ViolationKind::DirSign, row, r.t, at(r), r.v, 0.0,
                 [&] { return fmt("dir %d but v = %.6f mm/s", r.dir, r.v); });
      if (rep_.wheel_base && rep_.wheel_max) {
        const double h = 0.5 * r.kappa * *rep_.wheel_base;
        const double wheel = std::max(std::abs(r.v * (1.0 - h)), std::abs(r.v * (1.0 + h)));
        if (wheel > *rep_.wheel_max * (1.0 + tol_.wheel_relative) + vs)
          rec_.add(ViolationKind::WheelSpeed, row, r.t, at(r), wheel, *rep_.wheel_max,
                   [&] { return fmt("wheel speed %.3f mm/s > %.3f mm/s", wheel, *rep_.wheel_max); });
      }
      const bool kind_ok = r.kind == 'O' || r.kind == 'C' || r.kind == 'I' || r.kind == 'S' || r.kind == 'L';
      if (!kind_ok) {
        rec_.add(ViolationKind::Label, row, r.t, at(r), 0.0, 0.0, [&] {
          return fmt("kind '%c' is not one of O C I S L", r.kind >= 32 && r.kind < 127 ? r.kind : '?');
        });
      } else if ((r.kind == 'L') != (r.section == -1)) {
        rec_.add(ViolationKind::Label, row, r.t, at(r), 0.0, 0.0, [&] {
          return r.kind == 'L' ? fmt("a link row (kind L) with section %d (links have section -1)", r.section)
                               : fmt("a kind %c row with section -1 (only links have no section)", r.kind);
        });
      } else if (i > 0 && r.cut < rows_[i - 1].cut) {
        rec_.add(ViolationKind::Label, row, r.t, at(r), 0.0, 0.0,
                 [&] { return fmt("cut index goes back from %d to %d", rows_[i - 1].cut, r.cut); });
      }
      if (i == 0) continue;
      const TrajectoryRow& p = rows_[i - 1];
      const Step& s = steps_[i - 1];
      const double dt = r.t - p.t;
      if (dt < -tol_.time_resolution) {
        rec_.add(ViolationKind::TimeOrder, row, r.t, at(r), -dt, 0.0,
                 [&] { return fmt("t goes back by %.6f s (from %.6f s)", -dt, p.t); });
        continue;
      }
      if ((p.v > vs && r.v < -vs) || (p.v < -vs && r.v > vs))
        rec_.add(ViolationKind::DirSign, row, r.t, at(r), r.v, 0.0, [&] {
          return fmt("v changes sign (%.3f to %.3f mm/s) without a stopped row between", p.v, r.v);
        });
      if (!s.lifted && s.length > feed * (1.0 + tol_.speed_relative) * std::max(dt, 0.0) +
                                      2.0 * tol_.position_resolution + feed * tol_.time_resolution) {
        const double speed = s.length / std::max(dt, tol_.time_resolution);
        rec_.add(ViolationKind::Speed, row - 1, p.t, at(p), speed, feed, [&] {
          return fmt("moves %.3f mm in %.6f s (%.3f mm/s > feed %.3f mm/s)", s.length, std::max(dt, 0.0), speed, feed);
        });
      }
      if (rep_.accel) {
        const double dv = std::abs(r.v - p.v);
        // t is written to the time resolution: two rows that print the same t may still be
        // that far apart, as the speed check above allows.
        if (dv > *rep_.accel * (1.0 + tol_.accel_relative) * (std::max(dt, 0.0) + tol_.time_resolution) +
                     2.0 * tol_.speed_resolution) {
          const double a = dv / std::max(dt, tol_.time_resolution);
          rec_.add(ViolationKind::Accel, row, r.t, at(r), a, *rep_.accel, [&] {
            return fmt("acceleration %.3f mm/s^2 > %.3f mm/s^2", a, *rep_.accel);
          });
        }
      }
    }
  }

  const std::vector<TrajectoryRow>& rows_;
  const geometry::Outline& target_;
  const std::vector<geometry::Polyline>& unreachable_;
  const CheckOptions& opt_;
  const Tolerances& tol_;
  CheckReport rep_;
  Recorder rec_;
  double kmax_ = 0.0;
  std::vector<Step> steps_;
};

}  // namespace

const char* name(Check c) {
  switch (c) {
    case Check::Motion: return "motion";
    case Check::Curvature: return "curvature";
    case Check::Reverse: return "reverse";
    case Check::Part: return "part";
    case Check::Coverage: return "coverage";
    case Check::Limits: return "limits";
  }
  return "?";
}

const char* name(ViolationKind k) {
  switch (k) {
    case ViolationKind::Heading: return "heading";
    case ViolationKind::Pivot: return "pivot";
    case ViolationKind::ThetaJump: return "theta_jump";
    case ViolationKind::Curvature: return "curvature";
    case ViolationKind::KappaColumn: return "kappa_column";
    case ViolationKind::ReverseOffKerf: return "reverse_off_kerf";
    case ViolationKind::ReverseHeading: return "reverse_heading";
    case ViolationKind::EntersPart: return "enters_part";
    case ViolationKind::Uncovered: return "uncovered";
    case ViolationKind::TimeOrder: return "time_order";
    case ViolationKind::Speed: return "speed";
    case ViolationKind::Accel: return "accel";
    case ViolationKind::WheelSpeed: return "wheel_speed";
    case ViolationKind::DirSign: return "dir_sign";
    case ViolationKind::Label: return "label";
  }
  return "?";
}

Check check_of(ViolationKind k) {
  switch (k) {
    case ViolationKind::Heading:
    case ViolationKind::Pivot:
    case ViolationKind::ThetaJump: return Check::Motion;
    case ViolationKind::Curvature:
    case ViolationKind::KappaColumn: return Check::Curvature;
    case ViolationKind::ReverseOffKerf:
    case ViolationKind::ReverseHeading: return Check::Reverse;
    case ViolationKind::EntersPart: return Check::Part;
    case ViolationKind::Uncovered: return Check::Coverage;
    default: return Check::Limits;
  }
}

size_t CheckReport::count(Check c) const {
  size_t n = 0;
  for (size_t k = 0; k < kViolationKindCount; ++k)
    if (check_of(static_cast<ViolationKind>(k)) == c) n += counts[k];
  return n;
}

bool CheckReport::ok() const {
  for (size_t n : counts)
    if (n) return false;
  return true;
}

CheckReport check_trajectory(const formats::Trajectory& trajectory, const geometry::Outline& target,
                             const std::vector<geometry::Polyline>& unreachable, const CheckOptions& options) {
  return Checker(trajectory, target, unreachable, options).run();
}

}  // namespace kerf::check
