// Check (6): time order, speed, acceleration, wheel speeds, dir and the label
// columns (docs/check.md).
#include <algorithm>
#include <cmath>

#include "check/check_context.hpp"

namespace kerf::check::detail {

namespace {

// Row i on its own: speed, dir, wheel speeds, kind, section and cut.
void row_limits(Context& c, size_t i) {
  const double feed = c.rep.feed;
  const double vmax = feed * (1.0 + c.tol.speed_relative) + c.tol.speed_resolution;
  const double vs = c.tol.speed_resolution;
  const TrajectoryRow& r = c.rows[i];
  const long row = static_cast<long>(i);
  if (std::abs(r.v) > vmax)
    c.rec.add(ViolationKind::Speed, row, r.t, at(r), std::abs(r.v), feed,
              [&] { return fmt("speed %.3f mm/s > feed %.3f mm/s", std::abs(r.v), feed); });
  if ((r.v > vs && r.dir != 1) || (r.v < -vs && r.dir != -1) || r.dir < -1 || r.dir > 1)
    c.rec.add(ViolationKind::DirSign, row, r.t, at(r), r.v, 0.0,
              [&] { return fmt("dir %d but v = %.6f mm/s", r.dir, r.v); });
  if (c.rep.wheel_base && c.rep.wheel_max) {
    const double h = 0.5 * r.kappa * *c.rep.wheel_base;
    const double wheel = std::max(std::abs(r.v * (1.0 - h)), std::abs(r.v * (1.0 + h)));
    if (wheel > *c.rep.wheel_max * (1.0 + c.tol.wheel_relative) + vs)
      c.rec.add(ViolationKind::WheelSpeed, row, r.t, at(r), wheel, *c.rep.wheel_max,
                [&] { return fmt("wheel speed %.3f mm/s > %.3f mm/s", wheel, *c.rep.wheel_max); });
  }
  const bool kind_ok = r.kind == 'O' || r.kind == 'C' || r.kind == 'I' || r.kind == 'S' || r.kind == 'L';
  if (!kind_ok) {
    c.rec.add(ViolationKind::Label, row, r.t, at(r), 0.0, 0.0,
              [&] { return fmt("kind '%c' is not one of O C I S L", r.kind >= 32 && r.kind < 127 ? r.kind : '?'); });
  } else if ((r.kind == 'L') != (r.section == -1)) {
    c.rec.add(ViolationKind::Label, row, r.t, at(r), 0.0, 0.0, [&] {
      return r.kind == 'L' ? fmt("a link row (kind L) with section %d (links "
                                 "have section -1)",
                                 r.section)
                           : fmt("a kind %c row with section -1 (only links "
                                 "have no section)",
                                 r.kind);
    });
  } else if (i > 0 && r.cut < c.rows[i - 1].cut) {
    c.rec.add(ViolationKind::Label, row, r.t, at(r), 0.0, 0.0,
              [&] { return fmt("cut index goes back from %d to %d", c.rows[i - 1].cut, r.cut); });
  }
}

// Row i against row i - 1: time order, sign changes, distance per time,
// acceleration.
void pair_limits(Context& c, size_t i) {
  const double feed = c.rep.feed;
  const double vs = c.tol.speed_resolution;
  const TrajectoryRow& r = c.rows[i];
  const long row = static_cast<long>(i);
  const TrajectoryRow& p = c.rows[i - 1];
  const Step& s = c.steps[i - 1];
  const double dt = r.t - p.t;
  if (dt < -c.tol.time_resolution) {
    c.rec.add(ViolationKind::TimeOrder, row, r.t, at(r), -dt, 0.0,
              [&] { return fmt("t goes back by %.6f s (from %.6f s)", -dt, p.t); });
    return;
  }
  if ((p.v > vs && r.v < -vs) || (p.v < -vs && r.v > vs))
    c.rec.add(ViolationKind::DirSign, row, r.t, at(r), r.v, 0.0,
              [&] { return fmt("v changes sign (%.3f to %.3f mm/s) without a stopped row between", p.v, r.v); });
  if (!s.lifted && s.length > feed * (1.0 + c.tol.speed_relative) * std::max(dt, 0.0) +
                                  2.0 * c.tol.position_resolution + feed * c.tol.time_resolution) {
    const double speed = s.length / std::max(dt, c.tol.time_resolution);
    c.rec.add(ViolationKind::Speed, row - 1, p.t, at(p), speed, feed, [&] {
      return fmt("moves %.3f mm in %.6f s (%.3f mm/s > feed %.3f mm/s)", s.length, std::max(dt, 0.0), speed, feed);
    });
  }
  if (c.rep.accel) {
    const double dv = std::abs(r.v - p.v);
    // t is written to the time resolution: two rows that print the same t may
    // still be that far apart, as the speed check above allows.
    if (dv > *c.rep.accel * (1.0 + c.tol.accel_relative) * (std::max(dt, 0.0) + c.tol.time_resolution) +
                 2.0 * c.tol.speed_resolution) {
      const double a = dv / std::max(dt, c.tol.time_resolution);
      c.rec.add(ViolationKind::Accel, row, r.t, at(r), a, *c.rep.accel,
                [&] { return fmt("acceleration %.3f mm/s^2 > %.3f mm/s^2", a, *c.rep.accel); });
    }
  }
}

}  // namespace

// (6) Time, speed, acceleration, wheel speeds, dir and the label columns, row
// by row (the order in which violations of a kind arrive decides how they merge
// into runs).
void check_limits(Context& c) {
  for (size_t i = 0; i < c.rows.size(); ++i) {
    ++c.rep.checked[static_cast<size_t>(Check::Limits)];
    row_limits(c, i);
    if (i > 0) pair_limits(c, i);
  }
}

}  // namespace kerf::check::detail
