// Internal to kerf_check: what every check of check.cpp shares (the rows, their steps, the
// report and its recorder), and the small helpers their messages use. Not a public header.
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "check/check.hpp"
#include "check/material.hpp"
#include "check/recorder.hpp"
#include "geometry/types.hpp"

namespace kerf::check::detail {

using formats::TrajectoryRow;
using geometry::Point;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline double wrap_pi(double a) { return a - 2.0 * kPi * std::round(a / (2.0 * kPi)); }
inline double deg(double rad) { return rad * 180.0 / kPi; }
inline Point at(const TrajectoryRow& r) { return {r.x, r.y}; }
inline Point lerp(Point a, Point b, double f) { return a + f * (b - a); }

// printf-style text for messages.
template <class... A>
std::string fmt(const char* f, A... a) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

// "1/98.2 mm" for a measured curvature, "1/127 mm" for a limit.
inline std::string per_mm(double kappa, bool limit = false) {
  if (kappa <= 0.0) return "0";
  return fmt(limit ? "1/%g mm" : "1/%.1f mm", 1.0 / kappa);
}

// What the checks need to know about the move from row i to row i + 1.
struct Step {
  Point chord;
  double length = 0.0;
  double dtheta = 0.0;  // with a 2 pi jump removed
  int sigma = 0;        // +1 forward, -1 reverse, 0 no motion
  bool lifted = false;  // cut index changes: the blade leaves the material here
  bool still = false;
};

// The trajectory as every check sees it: rows, the steps between them, the parameters in use
// (in `rep`) and where violations go.
struct Context {
  const std::vector<TrajectoryRow>& rows;
  const Tolerances& tol;
  CheckReport& rep;
  Recorder& rec;
  std::vector<Step> steps;  // steps[i]: row i to row i + 1
  double kmax = 0.0;        // 1 / Rmin
};

// Fills c.steps and the report's lengths and duration.
void measure_steps(Context& c);

// The six checks (docs/check.md), each counting what it examined and recording violations.
void check_motion_and_curvature(Context& c);                                      // (1), (2)
void check_reverse(Context& c);                                                    // (3)
void check_part(Context& c, const Material& material);                            // (4)
void check_coverage(Context& c, const Material& material, const geometry::Outline& target,
                    const std::vector<geometry::Polyline>& unreachable);           // (5)
void check_limits(Context& c);                                                     // (6)

}  // namespace kerf::check::detail
