// Which Dubins words must turn more than pi, decided without solving them (dubins.hpp).
// The frame is dubins.cpp's: the start at the origin heading +x, lengths in units of rho,
// the goal at (x, y) heading phi; R-first words are the L-first words of the mirrored
// problem. Each test reads an arc's angle off the sign of a sine or a cosine, and proves a
// range only when that value is beyond kMargin: far above the rounding of the inputs (phi's
// sine and cosine come from the difference formula, within 3e-12 at |heading| <= kMaxHeading)
// and above mod2pi's snap (1e-10), so an arc snapped to 0 never undoes a proof.
#include <algorithm>
#include <cmath>

#include "planner/dubins.hpp"

namespace kerf::planner {
namespace {

constexpr double kMargin = 1e-7;
constexpr unsigned kAllWords = (1u << kAllDubinsWords.size()) - 1;
constexpr double kMaxHeading = 1e4;      // rad
constexpr double kMaxCoordinate = 1e6;   // in units of rho: keeps the solver's tol below 1e-4
// Centre distances (in rho) this close to where a word changes form (LSL: the same circle;
// LSR: 2, the circles touch; LRL: 0 and 4) are left to the solver.
constexpr double kNearForm = 1e-3;

struct Frame {
  double x, y;  // goal position
  double s, c;  // sin and cos of phi
  Frame mirrored() const { return {x, -y, -s, c}; }
};

bool below(double v, double scale) { return v < -kMargin * scale; }

// LSL: t = the centre line's angle, q = phi - t, both mod 2 pi, so t + q is congruent to phi.
// More than pi when phi mod 2 pi is (sin phi < 0), when t is (the centre line v points below
// the x-axis) or when q is (phi's heading lies clockwise of v).
bool lsl_beyond(const Frame& f) {
  if (below(f.s, 1.0)) return true;
  const double vx = f.x - f.s, vy = f.y + f.c - 1.0, d = std::sqrt(vx * vx + vy * vy);
  if (d < kNearForm) return false;
  return below(vy, d) || below(vx * f.s - vy * f.c, d);
}

// LSR: the straight's heading psi is the angle of u (as in dubins.cpp's lsr, |u| = d^2);
// t = psi and q = psi - phi, both mod 2 pi. More than pi when t is, when q is, or when
// cos t + cos q < 0 (then t + q > pi whatever t and q are).
bool lsr_beyond(const Frame& f) {
  const double vx = f.x + f.s, vy = f.y - f.c - 1.0, d = std::sqrt(vx * vx + vy * vy);
  if (d < 2.0 - kNearForm) return true;  // the circles overlap: no LSR at all
  if (d < 2.0 + kNearForm) return false;
  const double p = std::sqrt((d - 2.0) * (d + 2.0));
  const double ux = p * vx - 2.0 * vy, uy = 2.0 * vx + p * vy, n = d * d;
  return below(uy, n) || below(uy * f.c - ux * f.s, n) || below(ux + ux * f.c + uy * f.s, n);
}

// LRL: the middle circle touches both left circles at +-alpha off the centre line
// (cos alpha = d / 4). The + placement's middle arc, pi + 2 alpha, alone turns more than pi;
// the - placement turns t + (pi - 2 alpha) + q, with t + q congruent to
// R = phi + pi - 2 alpha, so at most pi only when R mod 2 pi is at most 2 alpha and t
// (the first arc, ending at heading h1) at most R.
bool lrl_beyond(const Frame& f) {
  const double vx = f.x - f.s, vy = f.y + f.c - 1.0, d = std::sqrt(vx * vx + vy * vy);
  if (d > 4.0 + kNearForm) return true;  // the circles are too far apart: no LRL at all
  if (d < 10.0 * kNearForm || d > 4.0 - kNearForm) return false;
  const double ca = 0.25 * d, sa = std::sqrt(1.0 - ca * ca);
  const double c2 = 2.0 * ca * ca - 1.0, s2 = 2.0 * sa * ca;  // of 2 alpha
  const double rx = -f.c * c2 - f.s * s2, ry = f.c * s2 - f.s * c2;  // heading R
  if (below(ry, 1.0) || below(rx * s2 - ry * c2, 1.0)) return true;
  const double ex = vx / d, ey = vy / d;  // the centre line turned by -alpha, then +pi/2: h1
  const double h1x = ex * sa - ey * ca, h1y = ex * ca + ey * sa;
  return below(h1y, 1.0) || below(h1x * ry - h1y * rx, 1.0);
}

// Any forward path of curvature <= 1 whose headings vary by at most pi in all (a Dubins
// word's turn) changes heading by phi_u in net, |phi_u| <= pi and congruent to phi. Its
// headings then stay within pi/2 of phi_u / 2, and it passes each heading between 0 and
// phi_u at a rate of at most 1, so it advances along phi_u / 2 by at least
// 2 sin(|phi_u| / 2). A goal short of that is reached only by words that turn more than pi.
// The margin covers the solver's tolerances too: its words may miss the goal by ~4 tol.
constexpr double kAnyPathMargin = 1e-5;
constexpr double kAnyPathMaxCoordinate = 1e3;  // in units of rho: keeps tol <= 1e-7
constexpr double kNearHalfTurn = 1e-7;         // |sin phi| below it with cos phi < 0: phi_u = +-pi

bool any_path_beyond(const Frame& f) {
  const double slack = kAnyPathMargin * (1.0 + std::abs(f.x) + std::abs(f.y));
  const auto short_of = [&](double ch, double sh) { return f.x * ch + f.y * sh - 2.0 * std::abs(sh) < -slack; };
  // cos and sin of phi_u / 2, each from the half-angle form that is well conditioned.
  if (f.c >= 0.0) {
    const double ch = std::sqrt(0.5 * (1.0 + f.c));
    return short_of(ch, f.s / (2.0 * ch));
  }
  const double sh = std::sqrt(0.5 * (1.0 - f.c)), ch = std::abs(f.s) / (2.0 * sh);
  if (std::abs(f.s) > kNearHalfTurn) return short_of(ch, f.s > 0 ? sh : -sh);
  return short_of(ch, sh) && short_of(ch, -sh);
}

bool decidable(const TrigPose& from, const TrigPose& to, double rho) {
  if (!(rho > 0.0) || !std::isfinite(rho)) return false;
  const double lim = kMaxCoordinate * rho;
  return std::abs(from.pose.theta) <= kMaxHeading && std::abs(to.pose.theta) <= kMaxHeading &&
         std::abs(from.pose.p.x) <= lim && std::abs(from.pose.p.y) <= lim && std::abs(to.pose.p.x) <= lim &&
         std::abs(to.pose.p.y) <= lim;
}

}  // namespace

TrigPose::TrigPose(Pose p) : pose(p), sn(std::sin(p.theta)), cs(std::cos(p.theta)) {}

unsigned dubins_turn_beyond_pi(const TrigPose& from, const TrigPose& to, double rho) {
  if (!decidable(from, to, rho)) return 0;
  const double dx = to.pose.p.x - from.pose.p.x, dy = to.pose.p.y - from.pose.p.y;
  const Frame g{(from.cs * dx + from.sn * dy) / rho, (from.cs * dy - from.sn * dx) / rho,
                to.sn * from.cs - to.cs * from.sn, to.cs * from.cs + to.sn * from.sn};
  const double scale = std::max({std::abs(from.pose.p.x), std::abs(from.pose.p.y), std::abs(to.pose.p.x),
                                 std::abs(to.pose.p.y)});
  if (scale <= kAnyPathMaxCoordinate * rho && any_path_beyond(g)) return kAllWords;
  const Frame m = g.mirrored();
  // Bits in kAllDubinsWords order: LSL, LSR, RSL, RSR, RLR, LRL.
  return (lsl_beyond(g) ? 1u : 0u) | (lsr_beyond(g) ? 2u : 0u) | (lsr_beyond(m) ? 4u : 0u) |
         (lsl_beyond(m) ? 8u : 0u) | (lrl_beyond(m) ? 16u : 0u) | (lrl_beyond(g) ? 32u : 0u);
}

}  // namespace kerf::planner
