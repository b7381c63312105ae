// Test helpers: kerf-sim's truth log read back, and how far the true blade point strayed
// from the plan (the figures docs/executor.md reports). Brute force over the plan's
// segments: exact, and fast enough for the samples.
#pragma once

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "formats/trajectory.hpp"

namespace kerf::test {

struct TruthRow {
  double t = 0, x = 0, y = 0, theta = 0, ul = 0, ur = 0, ul_cmd = 0, ur_cmd = 0;
  std::string mode;
};

inline std::vector<TruthRow> read_truth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<TruthRow> rows;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line.rfind("t,x,y,theta,ul,ur,ul_cmd,ur_cmd,mode", 0) != 0) throw std::runtime_error(path + ": not a truth log");
      header = true;
      continue;
    }
    std::stringstream ss(line);
    TruthRow r;
    char c;
    ss >> r.t >> c >> r.x >> c >> r.y >> c >> r.theta >> c >> r.ul >> c >> r.ur >> c >> r.ul_cmd >> c >> r.ur_cmd >> c;
    std::getline(ss, r.mode);
    if (ss.fail() && r.mode.empty()) continue;  // a partial last line
    rows.push_back(r);
  }
  return rows;
}

// Distance (mm) from (x, y) to the polyline through the plan's rows.
inline double distance_to_plan(const std::vector<formats::TrajectoryRow>& plan, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < plan.size(); ++i) {
    const double ax = plan[i].x, ay = plan[i].y;
    const double dx = plan[i + 1].x - ax, dy = plan[i + 1].y - ay;
    const double len2 = dx * dx + dy * dy;
    const double f = len2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(x - ax - f * dx, y - ay - f * dy));
  }
  if (plan.size() == 1) best = std::hypot(x - plan[0].x, y - plan[0].y);
  return best;
}

struct ErrorFigures {
  double peak = 0, rms = 0;
  size_t samples = 0;
  double peak_t = 0, peak_x = 0, peak_y = 0;  // where the peak is (truth time, mm)
};

// Over the truth rows from the first command that moved the robot to the last row.
inline ErrorFigures truth_vs_plan(const std::vector<formats::TrajectoryRow>& plan, const std::vector<TruthRow>& truth) {
  ErrorFigures f;
  double sum = 0;
  bool started = false;
  for (const TruthRow& r : truth) {
    started = started || r.ul_cmd != 0 || r.ur_cmd != 0;
    if (!started) continue;
    const double d = distance_to_plan(plan, r.x, r.y);
    if (d > f.peak) f.peak = d, f.peak_t = r.t, f.peak_x = r.x, f.peak_y = r.y;
    sum += d * d;
    ++f.samples;
  }
  f.rms = f.samples ? std::sqrt(sum / static_cast<double>(f.samples)) : 0.0;
  return f;
}

// Radial error |distance to the centre - radius| over the rows within `band` mm of the
// circle (the lead-in and any link excluded).
inline ErrorFigures truth_vs_circle(const std::vector<TruthRow>& truth, double cx, double cy, double radius, double band) {
  ErrorFigures f;
  double sum = 0;
  for (const TruthRow& r : truth) {
    const double e = std::abs(std::hypot(r.x - cx, r.y - cy) - radius);
    if (e > band) continue;
    if (e > f.peak) f.peak = e, f.peak_t = r.t, f.peak_x = r.x, f.peak_y = r.y;
    sum += e * e;
    ++f.samples;
  }
  f.rms = f.samples ? std::sqrt(sum / static_cast<double>(f.samples)) : 0.0;
  return f;
}

}  // namespace kerf::test
