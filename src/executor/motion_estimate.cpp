#include "executor/motion_estimate.hpp"

#include <cmath>

namespace kerf::executor {

namespace {
// Below this turn over one arc, the straight-line formula is exact to rounding.
constexpr double kStraightTurn = 1e-9;  // rad
}  // namespace

std::optional<TimedPose> mean_pose(std::span<const PoseSample> samples, double latency) {
  if (samples.empty()) return std::nullopt;
  TimedPose m;
  for (const PoseSample& s : samples) {
    m.t += s.arrival;
    m.pose.x += s.x;
    m.pose.y += s.y;
    m.pose.theta += s.theta;
  }
  const double n = static_cast<double>(samples.size());
  m.t = m.t / n - latency;
  m.pose = {m.pose.x / n, m.pose.y / n, m.pose.theta / n};
  return m;
}

double MotionFit::speed() const { return std::hypot(vx, vy); }

std::optional<MotionFit> fit_motion(std::span<const PoseSample> samples) {
  if (samples.size() < 3) return std::nullopt;
  const double n = static_cast<double>(samples.size());
  double mt = 0, mx = 0, my = 0, mth = 0;
  for (const PoseSample& s : samples) {
    mt += s.arrival;
    mx += s.x;
    my += s.y;
    mth += s.theta;
  }
  mt /= n, mx /= n, my /= n, mth /= n;
  double stt = 0, stx = 0, sty = 0, stth = 0;
  for (const PoseSample& s : samples) {
    const double dt = s.arrival - mt;
    stt += dt * dt;
    stx += dt * (s.x - mx);
    sty += dt * (s.y - my);
    stth += dt * (s.theta - mth);
  }
  if (!(stt > 0)) return std::nullopt;
  return MotionFit{stx / stt, sty / stt, stth / stt};
}

Pose2 drive_arc(const Pose2& from, WheelSpeeds speeds, double dt, double wheel_base) {
  const double v = 0.5 * (speeds.left + speeds.right);
  const double omega = (speeds.right - speeds.left) / wheel_base;
  const double turn = omega * dt;
  Pose2 to = from;
  if (std::abs(turn) < kStraightTurn) {
    to.x += v * dt * std::cos(from.theta + 0.5 * turn);
    to.y += v * dt * std::sin(from.theta + 0.5 * turn);
  } else {
    const double r = v / omega;
    to.x += r * (std::sin(from.theta + turn) - std::sin(from.theta));
    to.y -= r * (std::cos(from.theta + turn) - std::cos(from.theta));
  }
  to.theta += turn;
  return to;
}

void CommandHistory::record(double t_effective, WheelSpeeds speeds) {
  while (!entries_.empty() && entries_.back().t >= t_effective) entries_.pop_back();
  entries_.push_back({t_effective, speeds});
}

void CommandHistory::prune(double t) {
  while (entries_.size() > 1 && entries_[1].t <= t) entries_.pop_front();
}

Pose2 CommandHistory::predict(const TimedPose& from, double t_to, double wheel_base) const {
  Pose2 p = from.pose;
  double t = from.t;
  WheelSpeeds current{};
  size_t i = 0;
  for (; i < entries_.size() && entries_[i].t <= t; ++i) current = entries_[i].speeds;
  while (t < t_to) {
    const double until = i < entries_.size() ? std::min(t_to, entries_[i].t) : t_to;
    p = drive_arc(p, current, until - t, wheel_base);
    t = until;
    if (i < entries_.size() && entries_[i].t <= t) current = entries_[i++].speeds;
  }
  return p;
}

}  // namespace kerf::executor
