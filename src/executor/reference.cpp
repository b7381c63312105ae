#include "executor/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kerf::executor {

namespace {

Motion motion_of(int dir) {
  return dir > 0 ? Motion::Forward : dir < 0 ? Motion::Reverse : Motion::Stopped;
}

bool standing(const formats::TrajectoryRow& r) { return r.dir == 0 && r.v == 0.0; }

}  // namespace

WheelSpeeds feed_forward(double v, double kappa, double wheel_base) {
  const double half = 0.5 * kappa * wheel_base;
  return {v * (1.0 - half), v * (1.0 + half)};
}

Reference::Reference(formats::Trajectory trajectory, double wheel_base)
    : trajectory_(std::move(trajectory)), wheel_base_(wheel_base) {
  const auto& rows = trajectory_.rows;
  if (rows.empty()) throw std::invalid_argument("the trajectory has no rows");
  // Stops: runs of consecutive standing rows (merged), plus the time they span.
  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    if (!standing(rows[i]) || !standing(rows[i + 1]) || rows[i + 1].t <= rows[i].t) continue;
    if (!stops_.empty() && stops_.back().t1 >= rows[i].t) stops_.back().t1 = rows[i + 1].t;
    else stops_.push_back({rows[i].t, rows[i + 1].t});
  }
}

size_t Reference::segment(double t) const {
  const auto& rows = trajectory_.rows;
  if (rows.size() < 2 || t <= rows.front().t) return 0;
  const auto it = std::upper_bound(rows.begin(), rows.end(), t,
                                   [](double v, const formats::TrajectoryRow& r) { return v < r.t; });
  const size_t i = static_cast<size_t>(it - rows.begin());
  return std::min(i == 0 ? 0 : i - 1, rows.size() - 2);
}

ReferenceSample Reference::at(double t) const {
  const auto& rows = trajectory_.rows;
  if (rows.size() == 1 || t <= rows.front().t || t >= rows.back().t) {
    const formats::TrajectoryRow& r = t >= rows.back().t ? rows.back() : rows.front();
    return {{r.x, r.y, r.theta}, r.v, r.kappa, motion_of(r.dir), r.section, r.kind};
  }
  const size_t i = segment(t);
  const formats::TrajectoryRow& a = rows[i];
  const formats::TrajectoryRow& b = rows[i + 1];
  const double span = b.t - a.t;
  const double f = span > 0 ? (t - a.t) / span : 1.0;
  auto lerp = [f](double p, double q) { return p + f * (q - p); };
  ReferenceSample s;
  s.pose = {lerp(a.x, b.x), lerp(a.y, b.y), lerp(a.theta, b.theta)};
  s.v = lerp(a.v, b.v);
  s.kappa = lerp(a.kappa, b.kappa);
  s.motion = motion_of(a.dir != 0 ? a.dir : b.dir);
  if (standing(a) && standing(b)) s.motion = Motion::Stopped;
  s.section = a.section;
  s.kind = a.kind;
  return s;
}

Motion Reference::motion_over(double ta, double tb) const {
  for (const StopInterval& s : stops_)
    if (s.t0 <= ta && tb <= s.t1) return Motion::Stopped;
  // Moving somewhere in the interval: the direction of the first moving instant.
  constexpr int kProbes = 4;  // the ends and three inner points: a step is short against the rows
  for (int k = 0; k <= kProbes; ++k) {
    const ReferenceSample s = at(ta + (tb - ta) * k / kProbes);
    if (s.motion != Motion::Stopped) return s.motion;
  }
  // Standing rows that are not a whole stop (the plan's last row): nothing to do but stand.
  return Motion::Stopped;
}

std::vector<ReferenceStep> Reference::horizon(double t0, double step, int n) const {
  std::vector<ReferenceStep> out;
  out.reserve(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double ta = t0 + k * step;
    const double tb = ta + step;
    const ReferenceSample mid = at(0.5 * (ta + tb));
    ReferenceStep s;
    s.pose = at(tb).pose;
    s.motion = motion_over(ta, tb);
    s.ff = s.motion == Motion::Stopped ? WheelSpeeds{} : feed_forward(mid.v, mid.kappa, wheel_base_);
    out.push_back(s);
  }
  return out;
}

const StopInterval* Reference::stop_at(double t) const {
  for (const StopInterval& s : stops_)
    if (s.t0 <= t && t <= s.t1) return &s;
  return nullptr;
}

double Reference::cross_track(const Pose2& p, double near_t, double window) const {
  const auto& rows = trajectory_.rows;
  const size_t first = segment(near_t - window);
  const size_t last = std::min(rows.size() - 1, segment(near_t + window) + 1);
  double best = std::numeric_limits<double>::infinity();
  double signed_best = 0.0;
  for (size_t i = first; i <= last; ++i) {
    const formats::TrajectoryRow& a = rows[i];
    const formats::TrajectoryRow& b = i + 1 <= last ? rows[i + 1] : rows[i];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double f = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double qx = a.x + f * dx, qy = a.y + f * dy;
    const double d = std::hypot(p.x - qx, p.y - qy);
    if (d >= best) continue;
    best = d;
    const double th = a.theta + f * (b.theta - a.theta);
    const double side = std::cos(th) * (p.y - qy) - std::sin(th) * (p.x - qx);
    signed_best = side >= 0 ? d : -d;
  }
  return signed_best;
}

}  // namespace kerf::executor
