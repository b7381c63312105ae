// Checks (1) motion along the heading and (2) curvature (docs/check.md).
#include <algorithm>
#include <cmath>

#include "check/check_context.hpp"

namespace kerf::check::detail {

namespace {

// (1) The chord of moving step i against its mean heading (or its opposite when reversing).
void heading(Context& c, size_t i, double kallow) {
  const Step& s = c.steps[i];
  const TrajectoryRow& a = c.rows[i];
  const double th = a.theta + 0.5 * s.dtheta;
  Point u{std::cos(th), std::sin(th)};
  if (s.sigma < 0) u = -1.0 * u;
  // A path with |curvature| <= K bends away from its chord by at most K L^2 / 4 against
  // the mean of its end headings (an S of two half arcs), and, staying within h of the
  // chord, keeps its heading within sqrt(4 K h) of it; plus h itself.
  const double along = geometry::dot(s.chord, u), lateral = std::abs(geometry::cross(u, s.chord));
  const double bend =
      std::min(kallow * s.length * s.length / 4.0, s.length * std::sqrt(4.0 * kallow * c.tol.heading_lateral));
  const double lim = c.tol.heading_lateral + bend + c.tol.position_resolution;
  if (lateral > lim || along < -lim) {
    const double off = std::atan2(lateral, along);
    c.rec.add(ViolationKind::Heading, static_cast<long>(i), a.t, at(a), off, std::asin(std::min(1.0, lim / s.length)),
              [&] {
                return fmt("%s %.2f deg off its heading%s (%.3f mm sideways over %.3f mm; limit %.3f mm)",
                           s.sigma < 0 ? "reverses" : "moves", deg(off), s.sigma < 0 ? " + 180" : "", lateral,
                           s.length, lim);
              });
  }
}

// (2) The turn of forward step i against 1/Rmin.
void curvature(Context& c, size_t i, double kallow) {
  const Step& s = c.steps[i];
  const TrajectoryRow& a = c.rows[i];
  const double turn = std::abs(s.dtheta);
  ++c.rep.checked[static_cast<size_t>(Check::Curvature)];
  const double k = 2.0 * std::sin(0.5 * std::min(turn, kPi)) / s.length;
  const double allowed = (kallow * (s.length + c.tol.position_resolution) + c.tol.angle_resolution) / s.length;
  if (k > allowed)
    c.rec.add(ViolationKind::Curvature, static_cast<long>(i), a.t, at(a), k, c.kmax, [&] {
      return "curvature " + per_mm(k) + " > " + per_mm(c.kmax, true) +
             fmt(" (turns %.2f deg over %.3f mm)", deg(turn), s.length);
    });
}

// (1) and (2) for step i: 2 pi jumps, pivots, heading, curvature.
void step_motion(Context& c, size_t i, double kallow) {
  const Step& s = c.steps[i];
  const TrajectoryRow& a = c.rows[i];
  const long row = static_cast<long>(i);
  const double raw = c.rows[i + 1].theta - a.theta;
  if (raw != s.dtheta) {
    c.rec.add(ViolationKind::ThetaJump, row + 1, c.rows[i + 1].t, at(c.rows[i + 1]), std::abs(raw), kPi, [&] {
      return fmt("theta jumps by %.4f rad (%+.0f x 2 pi) between rows: not unwrapped", raw,
                 std::round(raw / (2 * kPi)));
    });
  }
  if (s.lifted) return;
  ++c.rep.checked[static_cast<size_t>(Check::Motion)];
  const double turn = std::abs(s.dtheta);
  if (s.still) {
    if (turn > c.tol.angle_resolution + kallow * (s.length + c.tol.position_resolution))
      c.rec.add(ViolationKind::Pivot, row, a.t, at(a), turn, 0.0, [&] {
        return fmt("turns %.2f deg (%.4f rad) without moving (%.6f mm): a blade cannot pivot", deg(turn), turn,
                   s.length);
      });
    return;
  }
  heading(c, i, kallow);
  if (s.sigma > 0) curvature(c, i, kallow);
}

}  // namespace

// (1) heading, pivots, 2 pi jumps; (2) curvature, between rows and in the kappa column.
void check_motion_and_curvature(Context& c) {
  const double kallow = c.kmax * (1.0 + c.tol.curvature_relative);
  for (size_t i = 0; i < c.steps.size(); ++i) step_motion(c, i, kallow);
  for (size_t i = 0; i < c.rows.size(); ++i) {
    ++c.rep.checked[static_cast<size_t>(Check::Curvature)];
    const double k = std::abs(c.rows[i].kappa);
    if (k > kallow + 1e-9)
      c.rec.add(ViolationKind::KappaColumn, static_cast<long>(i), c.rows[i].t, at(c.rows[i]), k, c.kmax,
                [&] { return "kappa column " + per_mm(k) + " > " + per_mm(c.kmax, true); });
  }
}

}  // namespace kerf::check::detail
