// Synthetic plans and logs with known answers, for the kerf diff tests and benchmark: plans
// along closed-form curves at constant speed, poses taken from them (late, offset, noisy),
// and writers of the two log formats exactly as docs/executor.md gives them.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "formats/trajectory.hpp"
#include "tests/support/temp_dir.hpp"

namespace kerf::test::diff {

using kerf::test::TempDir;

struct Pose {
  double x = 0.0, y = 0.0, theta = 0.0;
};

using Curve = std::function<Pose(double u)>;  // theta unused: taken from the tangent

inline formats::TrajectoryMeta synthetic_meta(double feed, double dt) {
  formats::TrajectoryMeta m;
  m.rmin = 50.0;
  m.feed = feed;
  m.dt = dt;
  m.source = "synthetic";
  m.kerf_version = "test";
  return m;
}

// A plan along curve(u), u in [u0, u1], at constant speed `feed` (mm/s), one row every dt s.
// The curve is walked in fine steps and resampled by arc length; heading from the tangent,
// unwrapped. Every row is dir +1, kind `kind`, section 0, except the stationary end rows.
inline formats::Trajectory plan_along(const Curve& curve, double u0, double u1, double feed, double dt,
                                      char kind = 'O', int section = 0) {
  constexpr int kFineSteps = 200000;
  std::vector<Pose> fine(kFineSteps + 1);
  std::vector<double> s(kFineSteps + 1, 0.0);
  for (int i = 0; i <= kFineSteps; ++i) {
    fine[i] = curve(u0 + (u1 - u0) * i / kFineSteps);
    if (i > 0) s[i] = s[i - 1] + std::hypot(fine[i].x - fine[i - 1].x, fine[i].y - fine[i - 1].y);
  }
  formats::Trajectory traj;
  traj.meta = synthetic_meta(feed, dt);
  const double total = s.back();
  const int rows = static_cast<int>(std::floor(total / (feed * dt))) + 1;
  size_t j = 0;
  double last_theta = 0.0;
  for (int i = 0; i < rows; ++i) {
    const double target = std::min(total, feed * dt * i);
    while (j + 1 < s.size() - 1 && s[j + 1] < target) ++j;
    const double w = s[j + 1] > s[j] ? (target - s[j]) / (s[j + 1] - s[j]) : 0.0;
    formats::TrajectoryRow r;
    r.t = dt * i;
    r.x = fine[j].x + w * (fine[j + 1].x - fine[j].x);
    r.y = fine[j].y + w * (fine[j + 1].y - fine[j].y);
    double th = std::atan2(fine[j + 1].y - fine[j].y, fine[j + 1].x - fine[j].x);
    if (i > 0) th = last_theta + std::remainder(th - last_theta, 2.0 * M_PI);
    last_theta = th;
    r.theta = th;
    r.v = feed;
    r.dir = 1;
    r.kind = kind;
    r.section = section;
    traj.rows.push_back(r);
  }
  traj.rows.front().v = 0.0;
  traj.rows.front().dir = 0;
  traj.rows.back().v = 0.0;
  traj.rows.back().dir = 0;
  return traj;
}

inline Curve circle(double r, double cx = 0.0, double cy = 0.0) {
  return [=](double u) { return Pose{cx + r * std::cos(u), cy + r * std::sin(u), 0.0}; };
}

// Lemniscate of Gerono: crosses itself at the origin (u = 0, pi, 2 pi).
inline Curve figure_eight(double a) {
  return [=](double u) { return Pose{a * std::sin(u), a * std::sin(u) * std::cos(u), 0.0}; };
}

// The plan's pose at time t (linear between rows).
inline Pose plan_pose(const formats::Trajectory& plan, double t) {
  const auto& rows = plan.rows;
  if (t <= rows.front().t) return {rows.front().x, rows.front().y, rows.front().theta};
  if (t >= rows.back().t) return {rows.back().x, rows.back().y, rows.back().theta};
  size_t lo = 0, hi = rows.size() - 1;
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    (rows[mid].t <= t ? lo : hi) = mid;
  }
  const double w = (t - rows[lo].t) / (rows[hi].t - rows[lo].t);
  return {rows[lo].x + w * (rows[hi].x - rows[lo].x), rows[lo].y + w * (rows[hi].y - rows[lo].y),
          rows[lo].theta + w * (rows[hi].theta - rows[lo].theta)};
}

// One logged row as the tests build it.
struct SynthRow {
  double t = 0.0;
  Pose pose;
  double ul_ff = 0.0, ur_ff = 0.0, ul = 0.0, ur = 0.0;
  double solve_ms = 1.0;
  std::string status = "ok";
};

// A kerf-sim truth log: comments, header, rows.
inline void write_truth_log(const std::string& path, const std::vector<SynthRow>& rows) {
  std::ofstream out(path, std::ios::binary);
  out << "# kerf-sim truth log\n# profile synthetic\n";
  out << "t,x,y,theta,ul,ur,ul_cmd,ur_cmd,mode\n";
  char buf[256];
  for (const SynthRow& r : rows) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f,%.9f,%.3f,%.3f,%.3f,%.3f,full\n", r.t, r.pose.x, r.pose.y,
                  r.pose.theta, r.ul, r.ur, r.ul_ff, r.ur_ff);
    out << buf;
  }
}

// A kerf-run log: the magic line, settings, the header with the extra columns, rows, and
// `# stopped` lines.
inline void write_run_log(const std::string& path, const std::vector<SynthRow>& rows,
                          const std::vector<std::string>& trailer = {}) {
  std::ofstream out(path, std::ios::binary);
  out << "# kerf-run-log 1\n# program plan.traj.csv sha256 0000\n# horizon 10\n";
  out << "t,x_ref,y_ref,theta_ref,x,y,theta,ul_ff,ur_ff,ul,ur,cross_track,solve_ms,status,progress,section,kind\n";
  char buf[320];
  for (const SynthRow& r : rows) {
    std::snprintf(buf, sizeof buf, "%.6f,0,0,0,%.6f,%.6f,%.9f,%.3f,%.3f,%.3f,%.3f,0,%.3f,%s,0,0,O\n", r.t, r.pose.x,
                  r.pose.y, r.pose.theta, r.ul_ff, r.ur_ff, r.ul, r.ur, r.solve_ms, r.status.c_str());
    out << buf;
  }
  for (const std::string& line : trailer) out << line << "\n";
}

}  // namespace kerf::test::diff
