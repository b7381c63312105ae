// Dubins words solved in the frame of the start pose scaled by 1/rho: the start is at the
// origin heading +x, its left circle is centred at (0, 1) and its right circle at (0, -1).
// R-first words are the L-first words of the problem mirrored about the x-axis.
#include "planner/dubins.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace kerf::planner {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// An arc this close to a full turn ends where it started, so it is dropped: equal headings
// then need no loop.
double mod2pi(double a) {
  // Multiplying by 1/(2 pi) may round floor's argument across an integer; the fix-ups
  // below absorb that.
  double r = a - kTwoPi * std::floor(a * (1.0 / kTwoPi));
  if (r < 0.0) r += kTwoPi;
  if (r >= kTwoPi - kDubinsAngleSnap) r = 0.0;
  return r;
}

// Goal in the normalized start frame.
struct Local {
  double x, y;  // position
  double phi;   // heading change
  double s, c;  // sin(phi), cos(phi)
  double tol;   // contact tolerance in units of rho
  Local mirrored() const { return {x, -y, -phi, -s, c, tol}; }
};

// Normalized segment lengths (angles for arcs); ok = false when the word has no solution.
struct Tpq {
  double t = 0.0, p = 0.0, q = 0.0;
  bool ok = false;
  double sum() const { return t + p + q; }
};

// Debug builds check, as OMPL does, that every closed form's word reaches its goal: a
// tangency accepted within g.tol misses by up to tol, and each of the up to three arcs that
// mod2pi snaps to a whole turn by up to kDubinsAngleSnap (in units of rho).
constexpr double kReachRounding = 1e-12;  // trig and sums over <= 100 rho; dubins_test pins it
void assert_reaches([[maybe_unused]] const Local& g, [[maybe_unused]] const char* letters,
                    [[maybe_unused]] const Tpq& w) {
#ifndef NDEBUG
  if (!w.ok) return;
  const double len[3] = {w.t, w.p, w.q};
  double x = 0.0, y = 0.0, th = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (letters[i] == 'S') {
      x += len[i] * std::cos(th);
      y += len[i] * std::sin(th);
      continue;
    }
    const double sigma = letters[i] == 'L' ? 1.0 : -1.0;
    const double next = th + sigma * len[i];
    x += sigma * (std::sin(next) - std::sin(th));
    y += sigma * (std::cos(th) - std::cos(next));
    th = next;
  }
  const double slack = 4.0 * std::max(g.tol, kDubinsAngleSnap) + kReachRounding * (1.0 + w.sum());
  assert(std::hypot(x - g.x, y - g.y) <= slack && "dubins: the word misses its goal");
  assert(std::abs(std::remainder(th - g.phi, kTwoPi)) <= slack && "dubins: wrong end heading");
#endif
}

// Centre line from the start's left circle (0, 1) to one of the goal's circles. Plain
// sqrt, not hypot: normalized coordinates cannot overflow.
struct CentreLine {
  double vx, vy, d;
};
CentreLine to_goal_left(const Local& g) {
  const double vx = g.x - g.s, vy = g.y + g.c - 1.0;
  return {vx, vy, std::sqrt(vx * vx + vy * vy)};
}
CentreLine to_goal_right(const Local& g) {
  const double vx = g.x + g.s, vy = g.y - g.c - 1.0;
  return {vx, vy, std::sqrt(vx * vx + vy * vy)};
}

// LSL: outer tangent between the two left circles; its length is the centre distance.
// angle = atan2 of the centre line (shared with LRL).
Tpq lsl(const Local& g, const CentreLine& v, double angle) {
  const Tpq w = v.d <= g.tol ? Tpq{mod2pi(g.phi), 0.0, 0.0, true}  // same circle: one arc
                             : Tpq{mod2pi(angle), v.d, mod2pi(g.phi - angle), true};
  assert_reaches(g, "LSL", w);
  return w;
}

// LSR: inner tangent from the start's left circle to the goal's right circle. In the
// frame of the straight's heading psi the centre offset is (p, -2), so psi is the centre
// line's angle plus atan2(2, p): one atan2 of the rotated vector.
Tpq lsr(const Local& g, const CentreLine& v) {
  if (v.d < 2.0 - g.tol) return {};
  const double p = std::sqrt(std::max(0.0, (v.d - 2.0) * (v.d + 2.0)));
  const double psi = std::atan2(2.0 * v.vx + p * v.vy, p * v.vx - 2.0 * v.vy);
  const Tpq w{mod2pi(psi), p, mod2pi(psi - g.phi), true};
  assert_reaches(g, "LSR", w);
  return w;
}

// LRL: a middle right circle touching both left circles has its centre 2 from each, at
// +-alpha off the centre line. +alpha gives the middle arc pi + 2 alpha, -alpha gives
// pi - 2 alpha; keep the shorter total.
Tpq lrl(const Local& g, const CentreLine& v, double angle) {
  if (v.d > 4.0 + g.tol) return {};
  const double alpha = std::acos(std::min(1.0, 0.25 * v.d));
  const double base = angle + 0.5 * kPi;
  Tpq best;
  for (const double sign : {1.0, -1.0}) {
    Tpq w;
    w.t = mod2pi(base + sign * alpha);
    w.p = mod2pi(kPi + sign * 2.0 * alpha);
    w.q = mod2pi(g.phi - w.t + w.p);
    w.ok = true;
    if (!best.ok || w.sum() < best.sum()) best = w;
  }
  assert_reaches(g, "LRL", best);
  return best;
}

Tpq solve(const Local& g, DubinsWord word) {
  const bool mirror = word == DubinsWord::RSL || word == DubinsWord::RSR || word == DubinsWord::RLR;
  const Local h = mirror ? g.mirrored() : g;
  if (word == DubinsWord::LSR || word == DubinsWord::RSL) return lsr(h, to_goal_right(h));
  const CentreLine v = to_goal_left(h);
  const double angle = std::atan2(v.vy, v.vx);
  return word == DubinsWord::LSL || word == DubinsWord::RSR ? lsl(h, v, angle) : lrl(h, v, angle);
}

// The shortest word without solving every word: each word gets a lower bound on its
// normalized length from quantities it needs anyway (centre distances, the heading change),
// words are solved in increasing order of bound, and a word whose bound exceeds the best
// length found is skipped, saving its atan2. Bounds (r = mod2pi of the word's heading change):
//   CSC: t + q is congruent to r (LSL) or t - q is (LSR), so t + q >= r resp. min(r, 2pi - r);
//   CCC: the middle arc pi -+ 2 alpha >= 2 asin(d / 4) >= d / 2.
// kBoundSlack covers what breaks the congruence: up to three arcs snapped by
// kDubinsAngleSnap, and rounding of sums of <= 100 rho. With it a skipped word is strictly
// longer than the best, so the result, ties included (lowest DubinsWord wins), is the one
// solving all six gives; dubins_test's comparison with dubins_path per word pins that.
constexpr double kBoundSlack = 1e-8;

double csc_arc_bound(double r, bool same_side) {
  if (!same_side) return std::max(0.0, std::min(r, kTwoPi - r) - kBoundSlack);
  return r >= kTwoPi - kBoundSlack ? 0.0 : std::max(0.0, r - kBoundSlack);
}

// Quadrants of angles in [0, 2 pi), counted from +x, only where the angle is more than
// kQuadrantMargin (relative) from an axis; -1 where it is not.
constexpr double kQuadrantMargin = 1e-6;
int quadrant(const CentreLine& v) {
  const double m = kQuadrantMargin * v.d;
  if (std::abs(v.vx) <= m || std::abs(v.vy) <= m) return -1;
  return v.vy > 0 ? (v.vx > 0 ? 0 : 1) : (v.vx < 0 ? 2 : 3);
}
int quadrant(double r) {
  const double k = std::floor(r * (2.0 / kPi));
  return std::abs(r - k * 0.5 * kPi) <= kQuadrantMargin || std::abs(r - (k + 1) * 0.5 * kPi) <= kQuadrantMargin
             ? -1
             : static_cast<int>(k);
}

// LSL (and, mirrored, RSR): t + q is r when the centre line's angle a = t is at most r, and
// r + 2 pi when a > r; where the quadrants tell a > r clearly, the bound takes the extra turn.
double lsl_bound(const CentreLine& v, double r, double tol) {
  if (v.d <= tol) return csc_arc_bound(r, true);
  const int qa = quadrant(v), qr = quadrant(r);
  const bool extra_turn = qa >= 0 && qr >= 0 && qa > qr;
  return v.d + (extra_turn ? r + kTwoPi - kBoundSlack : csc_arc_bound(r, true));
}

struct Candidate {
  double bound;
  DubinsWord word;
};

struct BestWord {
  DubinsWord word = DubinsWord::LSL;
  Tpq w;
};

BestWord shortest_word(const Local& g) {
  const Local m = g.mirrored();
  const Local* frame[2] = {&g, &m};  // L-first words solve in g, R-first in m
  const CentreLine same[2] = {to_goal_left(g), to_goal_left(m)};    // LSL/LRL, RSR/RLR
  const CentreLine cross[2] = {to_goal_right(g), to_goal_right(m)};  // LSR, RSL
  const double r[2] = {mod2pi(g.phi), mod2pi(m.phi)};
  double angle[2] = {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::quiet_NaN()};  // atan2 of `same`, on demand
  std::array<Candidate, 6> cands;
  std::size_t n = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const double d = same[k].d;
    cands[n++] = {lsl_bound(same[k], r[k], g.tol), k == 0 ? DubinsWord::LSL : DubinsWord::RSR};
    if (cross[k].d >= 2.0 - g.tol) {
      const double p = std::sqrt(std::max(0.0, (cross[k].d - 2.0) * (cross[k].d + 2.0)));
      cands[n++] = {p + csc_arc_bound(r[k], false), k == 0 ? DubinsWord::LSR : DubinsWord::RSL};
    }
    if (d <= 4.0 + g.tol)
      cands[n++] = {std::max(0.0, 0.5 * d - kBoundSlack), k == 0 ? DubinsWord::LRL : DubinsWord::RLR};
  }
  // Insertion sort: at most six entries (std::sort here trips GCC 12's -Warray-bounds).
  for (std::size_t i = 1; i < n; ++i)
    for (std::size_t j = i; j > 0 && cands[j].bound < cands[j - 1].bound; --j)
      std::swap(cands[j], cands[j - 1]);
  BestWord best;
  for (std::size_t i = 0; i < n; ++i) {
    const DubinsWord word = cands[i].word;
    if (best.w.ok && cands[i].bound > best.w.sum()) break;
    const std::size_t k = word == DubinsWord::LSL || word == DubinsWord::LSR || word == DubinsWord::LRL ? 0 : 1;
    Tpq w;
    if (word == DubinsWord::LSR || word == DubinsWord::RSL) {
      w = lsr(*frame[k], cross[k]);
    } else {
      if (std::isnan(angle[k])) angle[k] = std::atan2(same[k].vy, same[k].vx);
      w = word == DubinsWord::LSL || word == DubinsWord::RSR ? lsl(*frame[k], same[k], angle[k])
                                                             : lrl(*frame[k], same[k], angle[k]);
    }
    if (!w.ok) continue;
    if (!best.w.ok || w.sum() < best.w.sum() || (w.sum() == best.w.sum() && word < best.word))
      best = {word, w};
  }
  return best;
}

void check_inputs(Pose from, Pose to, double rho) {
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw std::invalid_argument("dubins: turning radius must be positive and finite");
  if (!geometry::is_finite(from.p) || !geometry::is_finite(to.p) ||
      !std::isfinite(from.theta) || !std::isfinite(to.theta))
    throw std::invalid_argument("dubins: poses must be finite");
}

Local to_local(Pose from, Pose to, double rho) {
  check_inputs(from, to, rho);
  // Differences first: exact when the points are close, whatever their magnitude.
  const double dx = to.p.x - from.p.x;
  const double dy = to.p.y - from.p.y;
  const double c0 = std::cos(from.theta);
  const double s0 = std::sin(from.theta);
  const double phi = to.theta - from.theta;
  const double scale = std::max({std::abs(from.p.x), std::abs(from.p.y), std::abs(to.p.x),
                                 std::abs(to.p.y)});
  // A tangency missed by tol (in rho) moves the end by tol * rho: keep that within
  // kDubinsContactRelative of the scale. Rounding of the inputs is ~1e-16 of it.
  const double tol = kDubinsContactRelative * std::max(1.0, scale / rho);
  return {(c0 * dx + s0 * dy) / rho, (c0 * dy - s0 * dx) / rho, phi,
          std::sin(phi), std::cos(phi), tol};
}

constexpr SegmentKind kind_of(char letter) {
  return letter == 'L' ? SegmentKind::Left
                       : (letter == 'R' ? SegmentKind::Right : SegmentKind::Straight);
}

// Displacement along an arc of radius rho turning from heading 0 to heading 1 (sines and
// cosines given), sigma = +1 left, -1 right. Taken relative to the start point, never via
// the centre, so large coordinates cost nothing; the error is about eps * rho.
Point arc_offset(double sigma, double rho, double s0, double c0, double s1, double c1) {
  return {sigma * rho * (s1 - s0), sigma * rho * (c0 - c1)};
}

// The path from its word and normalized lengths. The heading's sine and cosine are carried
// from one segment to the next, so each segment costs one sincos; pose_at(segment, length)
// reproduces every end exactly.
// sn0, cs0: sin and cos of from.theta, shared by callers that build several words.
DubinsPath build(Pose from, double rho, DubinsWord word, const Tpq& w, double sn0, double cs0) {
  const std::string_view letters = to_string(word);
  DubinsPath path;
  path.start = from;
  path.rho = rho;
  path.word = word;
  const double normalized[3] = {w.t, w.p, w.q};
  Pose at = from;
  double sn = sn0, cs = cs0;
  for (std::size_t i = 0; i < 3; ++i) {
    DubinsSegment& seg = path.segments[i];
    seg.kind = kind_of(letters[i]);
    seg.length = rho * normalized[i];
    seg.start = at;
    if (seg.kind == SegmentKind::Straight) {
      at.p = at.p + seg.length * Point{cs, sn};
    } else {
      const double sigma = seg.kind == SegmentKind::Left ? 1.0 : -1.0;
      seg.radius = rho;
      seg.sweep = sigma * normalized[i];
      seg.centre = at.p + sigma * rho * Point{-sn, cs};
      if (seg.sweep != 0.0) {
        at.theta = at.theta + seg.sweep;
        const double sn1 = std::sin(at.theta), cs1 = std::cos(at.theta);
        at.p = at.p + arc_offset(sigma, rho, sn, cs, sn1, cs1);
        sn = sn1;
        cs = cs1;
      }
    }
    seg.end = at;
    path.lengths[i] = seg.length;
  }
  path.length = path.lengths[0] + path.lengths[1] + path.lengths[2];
  path.end = at;
  return path;
}

}  // namespace

std::string_view to_string(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL: return "LSL";
    case DubinsWord::LSR: return "LSR";
    case DubinsWord::RSL: return "RSL";
    case DubinsWord::RSR: return "RSR";
    case DubinsWord::RLR: return "RLR";
    case DubinsWord::LRL: return "LRL";
  }
  return "?";
}

std::string_view to_string(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::Left: return "L";
    case SegmentKind::Right: return "R";
    case SegmentKind::Straight: return "S";
  }
  return "?";
}

double curvature(const DubinsSegment& segment) {
  switch (segment.kind) {
    case SegmentKind::Left: return 1.0 / segment.radius;
    case SegmentKind::Right: return -1.0 / segment.radius;
    case SegmentKind::Straight: return 0.0;
  }
  return 0.0;
}

Pose pose_at(const DubinsSegment& segment, double u, double s0, double c0) {
  u = std::clamp(u, 0.0, segment.length);
  const Pose& s = segment.start;
  if (segment.kind == SegmentKind::Straight) return {s.p + u * Point{c0, s0}, s.theta};
  // A fraction of the sweep, so that u == length gives exactly the stored end.
  const double a = u == segment.length ? segment.sweep : segment.sweep * (u / segment.length);
  if (a == 0.0) return s;
  const double theta = s.theta + a;
  const double sigma = segment.kind == SegmentKind::Left ? 1.0 : -1.0;
  return {s.p + arc_offset(sigma, segment.radius, s0, c0, std::sin(theta), std::cos(theta)),
          theta};
}

Pose pose_at(const DubinsSegment& segment, double u) {
  return pose_at(segment, u, std::sin(segment.start.theta), std::cos(segment.start.theta));
}

SegmentKind segment_kind(DubinsWord word, std::size_t i) { return kind_of(to_string(word)[i]); }

std::optional<DubinsPath> dubins_path(Pose from, Pose to, double rho, DubinsWord word) {
  const Tpq w = solve(to_local(from, to, rho), word);
  if (!w.ok) return std::nullopt;
  return build(from, rho, word, w, std::sin(from.theta), std::cos(from.theta));
}

std::vector<DubinsPath> all_dubins_paths(Pose from, Pose to, double rho) {
  const Local g = to_local(from, to, rho);
  const double sn = std::sin(from.theta), cs = std::cos(from.theta);
  std::vector<DubinsPath> out;
  out.reserve(kAllDubinsWords.size());
  for (const DubinsWord word : kAllDubinsWords) {
    const Tpq w = solve(g, word);
    if (w.ok) out.push_back(build(from, rho, word, w, sn, cs));
  }
  return out;
}

namespace {

constexpr unsigned kAllWordsMask = (1u << kAllDubinsWords.size()) - 1;

// The words of `solve_mask` (bits as in dubins_turn_beyond_pi) that connect the poses and
// turn at most max_turn, shortest first, equal lengths in kAllDubinsWords order.
DubinsSolutions solutions_by_length(const Local& g, double rho, unsigned solve_mask, double max_turn) {
  DubinsSolutions out;
  for (std::size_t k = 0; k < kAllDubinsWords.size(); ++k) {
    if (!(solve_mask & (1u << k))) continue;
    const DubinsWord word = kAllDubinsWords[k];
    const Tpq w = solve(g, word);
    if (!w.ok) continue;
    DubinsSolution& s = out.words[out.count++];
    s.word = word;
    s.normalized = {w.t, w.p, w.q};
    // As build() sums them: lengths first, then left to right; sweeps of arcs only.
    const std::string_view letters = to_string(word);
    double lengths[3], turn = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      lengths[i] = rho * s.normalized[i];
      turn += letters[i] == 'S' ? 0.0 : std::abs(s.normalized[i]);
    }
    s.length = lengths[0] + lengths[1] + lengths[2];
    s.turn = turn;
    if (!(turn <= max_turn)) --out.count;
  }
  // Stable insertion sort (std::sort here trips GCC 12's -Warray-bounds): equal lengths
  // keep word order, as std::sort of six paths does (an insertion sort below 16 elements).
  for (std::size_t i = 1; i < out.count; ++i)
    for (std::size_t j = i; j > 0 && out.words[j].length < out.words[j - 1].length; --j)
      std::swap(out.words[j], out.words[j - 1]);
  return out;
}

}  // namespace

DubinsSolutions dubins_solutions_by_length(Pose from, Pose to, double rho) {
  return solutions_by_length(to_local(from, to, rho), rho, kAllWordsMask, INFINITY);
}

DubinsSolutions dubins_solutions_within_turn(const TrigPose& from, const TrigPose& to, double rho,
                                             double max_turn) {
  const unsigned skip = max_turn <= kPi ? dubins_turn_beyond_pi(from, to, rho) : 0u;
  if (skip == kAllWordsMask) return {};
  return solutions_by_length(to_local(from.pose, to.pose, rho), rho, kAllWordsMask & ~skip, max_turn);
}

DubinsPath dubins_build(Pose from, double rho, const DubinsSolution& solution) {
  const Tpq w{solution.normalized[0], solution.normalized[1], solution.normalized[2], true};
  return build(from, rho, solution.word, w, std::sin(from.theta), std::cos(from.theta));
}

DubinsPath dubins_build(const TrigPose& from, double rho, const DubinsSolution& solution) {
  const Tpq w{solution.normalized[0], solution.normalized[1], solution.normalized[2], true};
  return build(from.pose, rho, solution.word, w, from.sn, from.cs);
}

DubinsPath shortest_dubins(Pose from, Pose to, double rho) {
  const BestWord best = shortest_word(to_local(from, to, rho));  // LSL always exists
  return build(from, rho, best.word, best.w, std::sin(from.theta), std::cos(from.theta));
}

double shortest_dubins_length(Pose from, Pose to, double rho) {
  return rho * shortest_word(to_local(from, to, rho)).w.sum();
}

Pose pose_at(const DubinsPath& path, double s) {
  // The end exactly: s - l0 - l1 carries rounding of order eps * length, which a tiny last
  // arc would turn into a heading error of eps * length / rho.
  if (s >= path.length) return path.end;
  s = std::max(s, 0.0);
  for (std::size_t i = 0; i < 2; ++i) {
    const DubinsSegment& seg = path.segments[i];
    if (s <= seg.length) return pose_at(seg, s);
    s -= seg.length;
  }
  return pose_at(path.segments[2], s);
}

namespace {

void check_sample_steps(double max_step, double chord_tolerance) {
  if (!(max_step > 0.0)) throw std::invalid_argument("dubins sample: max_step must be > 0");
  if (!(chord_tolerance > 0.0))
    throw std::invalid_argument("dubins sample: chord_tolerance must be > 0");
}

// How many equal pieces a segment is sampled in: none longer than max_step, and on an arc
// none whose chord strays more than chord_tolerance from it. Shared by visit_samples and
// PathSamples, which must make the same poses.
std::size_t sample_pieces(const DubinsSegment& seg, double max_step, double chord_tolerance) {
  double step = max_step;
  if (seg.kind != SegmentKind::Straight && chord_tolerance < 2.0 * seg.radius) {
    // A chord over angle a deviates from its arc by r (1 - cos(a/2)).
    const double a = 2.0 * std::acos(1.0 - chord_tolerance / seg.radius);
    step = std::min(step, a * seg.radius);
  }
  const double pieces = std::ceil(seg.length / step);
  return pieces < 1.0 ? 1 : static_cast<std::size_t>(pieces);
}

}  // namespace

bool visit_samples(const DubinsPath& path, double max_step, double chord_tolerance,
                   const std::function<bool(const Pose&)>& visit) {
  check_sample_steps(max_step, chord_tolerance);
  if (!visit(path.start)) return false;
  for (const DubinsSegment& seg : path.segments) {
    if (!(seg.length > 0.0)) continue;
    const std::size_t n = sample_pieces(seg, max_step, chord_tolerance);
    for (std::size_t k = 1; k < n; ++k)
      if (!visit(pose_at(seg, seg.length * (static_cast<double>(k) / static_cast<double>(n))))) return false;
    if (!visit(seg.end)) return false;
  }
  return true;
}

PathSamples::PathSamples(const DubinsPath& path, double max_step, double chord_tolerance) : path_(path) {
  check_sample_steps(max_step, chord_tolerance);
  double arc = 0.0;
  for (std::size_t si = 0; si < path.segments.size(); ++si) {
    const DubinsSegment& seg = path.segments[si];
    if (!(seg.length > 0.0)) continue;
    const std::size_t n = sample_pieces(seg, max_step, chord_tolerance);
    pieces_[npieces_++] = Piece{si, count_, n, arc};
    count_ += n;
    arc += seg.length;
  }
}

const PathSamples::Piece& PathSamples::piece_of(std::size_t i) const {
  std::size_t p = 0;
  while (p + 1 < npieces_ && i >= pieces_[p + 1].first) ++p;
  return pieces_[p];
}

Pose PathSamples::pose(std::size_t i) const {
  if (i == 0) return path_.start;
  const Piece& pc = piece_of(i);
  const DubinsSegment& seg = path_.segments[pc.seg];
  const std::size_t k = i - pc.first + 1;
  if (k == pc.n) return seg.end;
  // The start heading's sine and cosine once per segment, not once per pose: half the
  // sincos of an arc's samples, all of a straight's (sincos was 12 % of the noisy blob's plan).
  if (!pc.trig_known) {
    pc.sn = std::sin(seg.start.theta);
    pc.cs = std::cos(seg.start.theta);
    pc.trig_known = true;
  }
  return pose_at(seg, seg.length * (static_cast<double>(k) / static_cast<double>(pc.n)), pc.sn, pc.cs);
}

double PathSamples::arc(std::size_t i) const {
  if (i == 0) return 0.0;
  const Piece& pc = piece_of(i);
  const double len = path_.segments[pc.seg].length;
  const std::size_t k = i - pc.first + 1;
  return pc.start_arc + len * (static_cast<double>(k) / static_cast<double>(pc.n));
}

std::vector<Pose> sample(const DubinsPath& path, double max_step, double chord_tolerance) {
  std::vector<Pose> out;
  visit_samples(path, max_step, chord_tolerance, [&out](const Pose& p) {
    out.push_back(p);
    return true;
  });
  return out;
}

}  // namespace kerf::planner
