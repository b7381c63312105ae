// `kerf view` (docs/report.md, "Viewer"): one self-contained HTML page that shows a plan, lets a
// person pan, zoom, hover and scrub through its trajectory, and overlays a logged run. The
// page's script, styles and data are all inside the file: it opens from disk, offline.
//
// Use:
//   1. ViewInput in = read_view_input("S.plan.json", run_log_path_or_nullopt);
//      (or make_view_input(parse_view_plan(json, where), trajectory, run) from memory);
//   2. write_view(in, "S.html")  (or render_view(in) for the bytes).
// It does NOT plan, check or judge a run: it draws what the files say.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "formats/trajectory.hpp"
#include "view/run_log.hpp"
#include "view/view_plan.hpp"

namespace kerf::view {

// A time the blade stands still: at a reversal (a dwell before backing out) or elsewhere.
struct ViewStop {
  double t0 = 0.0, t1 = 0.0;  // s
  Xy at;
  bool reversal = false;  // the blade moves on in the other direction
};

// Display tolerances of the decimated trajectory: linear interpolation in time between kept
// rows stays this close to every dropped row. Far below a pixel at any useful zoom, and ten
// times inside the viewer's 0.5 mm promise for the blade's position at a time.
struct DecimateSettings {
  double position_mm = 0.02;
  double heading_rad = 0.005;  // the heading arrow turns by well under a pixel
  double speed_mm_s = 0.2;     // the speed readout's last digit
};

struct ViewInput {
  ViewPlan plan;
  bool has_trajectory = false;
  formats::TrajectoryMeta meta;
  size_t trajectory_rows = 0;                   // before decimation
  std::vector<formats::TrajectoryRow> rows;     // decimated
  std::vector<ViewStop> stops;
  std::optional<RunLog> run;
  std::vector<RunSample> run_samples;           // decimated
  std::vector<std::string> warnings;            // the viewer's own (e.g. no trajectory)
};

// Fills section times, link geometry (the trajectory's link rows, matched to plan.json's
// links in id order by length), stops, and the decimated rows.
ViewInput make_view_input(ViewPlan plan, const std::optional<formats::Trajectory>& trajectory,
                          std::optional<RunLog> run, const DecimateSettings& settings = {});

// S.plan.json, the S.traj.csv beside it (missing: a page without the path, and a warning),
// and a run log if named (it needs the trajectory). Throws formats::InputError.
ViewInput read_view_input(const std::string& plan_json_path, const std::optional<std::string>& run_log_path,
                          const DecimateSettings& settings = {});

// The page's data block: one JSON object (schema in docs/report.md).
std::string view_data_json(const ViewInput& in);

// The whole HTML file.
std::string render_view(const ViewInput& in);

// Writes the page atomically. Throws formats::WriteError.
void write_view(const ViewInput& in, const std::string& html_path);

// Rows to keep for display: every row where kind, direction, section or cut changes (and the
// row before it), and enough others to stay within `settings`.
std::vector<size_t> decimate_trajectory(const std::vector<formats::TrajectoryRow>& rows,
                                        const DecimateSettings& settings);

}  // namespace kerf::view
