// The figures of `kerf diff` (docs/diff.md): how well a run followed its plan.
//
// Use: PlanPath plan(trajectory, file); Log log = read_log(run); DiffResult r = diff(plan, log);
// then print r (diff/output.hpp) or plot it (exporters/diff_plot.hpp). Everything is computed
// from the matches (diff/match.hpp); nothing here reads files or prints.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "diff/circle_fit.hpp"
#include "diff/log.hpp"
#include "diff/match.hpp"

namespace kerf::diff {

// Coverage: a stretch of the plan counts as covered when the run passed within this distance
// of it; 1 mm is the paper's pose accuracy (its Vicon system), so closer cannot be told apart.
inline constexpr double kCoverageToleranceMm = 1.0;
// A plan is "one circle" when all its cutting rows lie this close to a fitted circle: the rows
// are on the flattened curve (chord tolerance 0.01 mm), so 0.1 mm leaves room and still
// tells a circle from an ellipse or a polygon.
inline constexpr double kCircleToleranceMm = 0.1;
// Worst spots shown and labelled (top N, spaced out).
inline constexpr size_t kWorstSpots = 5;

// Figures of one error over a set of rows.
struct ErrorFigures {
  size_t rows = 0;
  double max = 0.0;   // largest |value|
  double rms = 0.0;   // root mean square
  double p95 = 0.0;   // 95th percentile of |value| (linear between order statistics)
  double mean = 0.0;  // signed mean
};

struct ErrorSet {
  ErrorFigures cross_track;  // mm, signed: left of the planned heading positive
  ErrorFigures along_track;  // s of lag, positive = behind; rows between leaving the start and arriving
  ErrorFigures heading;      // rad, logged minus planned
};

struct SectionFigures {
  int id = 0;  // plan.json section id
  char kind = 'O';
  ErrorSet errors;
};

// Kinds in the order O C I S L.
inline constexpr std::array<char, 5> kKinds = {'O', 'C', 'I', 'S', 'L'};

struct KindFigures {
  char kind = 'O';
  ErrorSet errors;
};

// Radial error about the fitted centre, when the plan is one circle (paper figure 5A).
struct RadialFigures {
  Circle circle;        // fitted to the plan's cutting rows
  ErrorFigures error;   // mm, distance from the centre minus the radius (positive outside)
};

struct CoverageFigures {
  double tolerance_mm = kCoverageToleranceMm;
  double planned_mm = 0.0;  // blade travel of the whole plan
  double covered_mm = 0.0;  // of it, passed within the tolerance
  double fraction = 0.0;    // covered / planned
  double reached_mm = 0.0;  // furthest plan travel the run was matched to
};

struct TimeFigures {
  double run_s = 0.0;      // from leaving the start to arriving (or to the last row)
  double plan_s = 0.0;     // the plan's duration
  bool arrived = false;    // the run reached the plan's end
  double log_span_s = 0.0; // first to last row of the log
};

// From a kerf-run log only.
struct RunFigures {
  std::array<size_t, kRunStatusCount> statuses{};  // rows per status
  std::vector<StopNote> stops;                      // `# stopped` lines
  size_t solves = 0;                                // rows with an MPC solve (ok, solve_failed)
  double solve_p50_ms = 0.0, solve_p99_ms = 0.0;
};

struct WorstSpot {
  size_t match = 0;  // index into DiffResult::matches
  double t = 0.0;    // s, log clock
  double plan_t = 0.0;
  double x = 0.0, y = 0.0;    // logged pose, mm
  double px = 0.0, py = 0.0;  // matched plan point, mm
  double cross_track = 0.0;   // mm, signed
  int section = -1;
  char kind = 'L';
  int dir = 0;
};

struct DiffOptions {
  double coverage_tolerance_mm = kCoverageToleranceMm;
  size_t worst_spots = kWorstSpots;
  MatchOptions match;
};

struct DiffResult {
  size_t log_rows = 0;
  size_t matched_rows = 0;  // rows with a pose
  ErrorSet overall;
  std::vector<SectionFigures> sections;  // by id, only those the run was matched to
  std::vector<KindFigures> kinds;        // in kKinds order, only those the run was matched to
  ErrorSet forward, reverse;             // by the plan's dir at the match
  std::optional<RadialFigures> radial;
  CoverageFigures coverage;
  TimeFigures time;
  std::optional<RunFigures> run;
  std::vector<WorstSpot> worst;          // largest |cross-track| first
  std::vector<Match> matches;
  std::vector<std::string> warnings;
};

// Matches the log to the plan and computes every figure. A log with no pose at all gives
// zero figures and a warning, not an error.
DiffResult diff(const PlanPath& plan, const Log& log, const DiffOptions& options = {});

// The p-th quantile (0..1) of the values, linear between order statistics; reorders them.
double quantile(std::vector<double>& values, double p);

}  // namespace kerf::diff
