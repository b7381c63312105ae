// A logged run for the viewer: a kerf-run log or a kerf-sim truth log (docs/executor.md), read
// by formats/run_log.hpp, with every row's cross-track error and the plan time it stands for.
// A kerf-run log carries both; a truth log has neither, so they are measured against the
// planned trajectory by kerf diff's matcher (diff/match.hpp). It does NOT judge the run (kerf diff does): it only prepares the display.
#pragma once

#include <string>
#include <vector>

#include "formats/trajectory.hpp"
#include "view/view_plan.hpp"

namespace kerf::view {

enum class RunLogKind { KerfRun, SimTruth };

struct RunSample {
  double t = 0.0;                 // s on the log's own clock
  double x = 0.0, y = 0.0, theta = 0.0;  // measured (or true) pose, mm, rad
  bool has_ref = false;           // kerf-run logs: the reference pose below is set
  double x_ref = 0.0, y_ref = 0.0, theta_ref = 0.0;
  double cross_track = 0.0;       // mm, signed, left positive
  double progress = 0.0;          // s: the plan time this row tracks
  int status = 0;                 // index into RunLog::statuses
};

// A place where the robot strayed furthest (a local maximum of |cross_track|).
struct WorstSpot {
  double t = 0.0, progress = 0.0;  // s
  Xy at;
  double cross_track = 0.0;        // mm, signed
};

struct RunLog {
  RunLogKind kind = RunLogKind::KerfRun;
  std::string file;
  std::vector<std::string> statuses;  // the status words met, in order of first appearance
  std::vector<RunSample> samples;
  std::vector<WorstSpot> worst;       // largest first
  std::string stopped;                // "# stopped REASON: message", without "# stopped "
};

// How many worst spots to list, and how far apart (in plan time) two of them must be so that
// one long excursion is listed once.
inline constexpr size_t kWorstSpots = 8;
inline constexpr double kWorstSeparation = 5.0;  // s

// Reads the log at `path`; `plan` is the trajectory it ran (for truth logs' cross-track and
// progress). Rows without a pose (a run log's rows before the first pose) are not shown.
// Throws formats::InputError naming the file, the line and the reason.
RunLog read_run_log(const std::string& path, const formats::Trajectory& plan);

}  // namespace kerf::view
