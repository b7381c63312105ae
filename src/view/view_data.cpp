// From saved files to what the page draws: section times, link geometry, stops, decimation.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unordered_map>

#include "formats/input_error.hpp"

#include "view/decimate.hpp"
#include "view/view.hpp"

namespace kerf::view {
namespace {

// A run of link rows may hold several links back to back; a link joins the run while the
// summed plan.json lengths stay within this fraction of the run's measured length (the
// trajectory's rows are chords of the links' arcs, and a stop may sit between two links).
constexpr double kLinkLengthSlack = 0.1;
// Stops shorter than this are the single still rows where a section ends, not a dwell.
constexpr double kMinStop = 0.1;  // s
// Run-log display tolerances: below the colour scale's resolution and a pixel.
constexpr double kRunPositionTolerance = 0.05;  // mm
constexpr double kRunCrossTrackTolerance = 0.1;  // mm
// The page places the robot by plan time, interpolating kept rows by `progress`: at 26.6 mm/s
// this is 0.13 mm of the pose.
constexpr double kRunProgressTolerance = 0.005;  // s

double length_of(const Polyline& p) {
  double s = 0.0;
  for (size_t i = 1; i < p.size(); ++i) s += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return s;
}

struct LinkRun {
  Polyline points;
  std::vector<double> times;  // s, one per point
};

std::vector<LinkRun> link_runs(const std::vector<formats::TrajectoryRow>& rows) {
  std::vector<LinkRun> runs;
  bool in_link = false;
  for (const auto& r : rows) {
    const bool link = r.kind == 'L';
    if (link && !in_link) runs.emplace_back();
    if (link) {
      runs.back().points.push_back({r.x, r.y});
      runs.back().times.push_back(r.t);
    }
    in_link = link;
  }
  return runs;
}

// Cuts a run at arc length `from`..`to` and gives that piece to `link`.
void give_piece(const LinkRun& run, double from, double to, ViewLink& link) {
  double s = 0.0;
  for (size_t i = 0; i < run.points.size(); ++i) {
    if (i > 0) s += std::hypot(run.points[i].x - run.points[i - 1].x, run.points[i].y - run.points[i - 1].y);
    if (s + 1e-9 < from || s > to + 1e-9) continue;
    if (link.t0 < 0.0) link.t0 = run.times[i];
    link.t1 = run.times[i];
    link.points.push_back(run.points[i]);
  }
}

void match_links(std::vector<ViewLink>& links, const std::vector<formats::TrajectoryRow>& rows) {
  std::vector<size_t> by_id(links.size());
  for (size_t i = 0; i < by_id.size(); ++i) by_id[i] = i;
  std::sort(by_id.begin(), by_id.end(), [&](size_t a, size_t b) { return links[a].id < links[b].id; });
  size_t next = 0;
  for (const LinkRun& run : link_runs(rows)) {
    if (next >= by_id.size()) break;
    const double measured = length_of(run.points);
    std::vector<size_t> group{by_id[next++]};
    double planned = links[group[0]].length;
    while (next < by_id.size() && planned + links[by_id[next]].length <= measured * (1.0 + kLinkLengthSlack)) {
      planned += links[by_id[next]].length;
      group.push_back(by_id[next++]);
    }
    // Share the run among the group in proportion to the planned lengths.
    const double scale = planned > 0.0 ? measured / planned : 0.0;
    double from = 0.0;
    for (size_t k = 0; k < group.size(); ++k) {
      const double to = k + 1 == group.size() ? measured : from + scale * links[group[k]].length;
      give_piece(run, from, to, links[group[k]]);
      from = to;
    }
  }
}

void add_section_times(std::vector<ViewSection>& sections, const std::vector<formats::TrajectoryRow>& rows) {
  std::unordered_map<int, size_t> index;
  for (size_t i = 0; i < sections.size(); ++i) index[sections[i].id] = i;
  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    const auto it = index.find(rows[i].section);
    if (it != index.end()) sections[it->second].time += rows[i + 1].t - rows[i].t;
  }
}

std::vector<ViewStop> find_stops(const std::vector<formats::TrajectoryRow>& rows) {
  std::vector<ViewStop> stops;
  size_t i = 0;
  while (i < rows.size()) {
    if (rows[i].dir != 0) {
      ++i;
      continue;
    }
    const size_t first = i;
    while (i < rows.size() && rows[i].dir == 0) ++i;
    const int before = first > 0 ? rows[first - 1].dir : 0;
    const int after = i < rows.size() ? rows[i].dir : 0;
    const double t1 = i < rows.size() ? rows[i].t : rows.back().t;
    if (t1 - rows[first].t < kMinStop) continue;
    stops.push_back({rows[first].t, t1, {rows[first].x, rows[first].y}, before != 0 && after != 0 && before != after});
  }
  return stops;
}

std::vector<RunSample> decimate_run(const std::vector<RunSample>& samples) {
  std::vector<double> t, x, y, xr, yr, e, p;
  std::vector<bool> forced(samples.size(), false);
  for (size_t i = 0; i < samples.size(); ++i) {
    const RunSample& s = samples[i];
    t.push_back(s.t), x.push_back(s.x), y.push_back(s.y), xr.push_back(s.x_ref), yr.push_back(s.y_ref);
    e.push_back(s.cross_track), p.push_back(s.progress);
    if (i > 0 && s.status != samples[i - 1].status) forced[i] = forced[i - 1] = true;
  }
  const std::vector<Channel> channels{{&x, kRunPositionTolerance}, {&y, kRunPositionTolerance},
                                      {&xr, kRunPositionTolerance}, {&yr, kRunPositionTolerance},
                                      {&e, kRunCrossTrackTolerance}, {&p, kRunProgressTolerance}};
  std::vector<RunSample> out;
  for (size_t i : decimate(t, channels, forced)) out.push_back(samples[i]);
  return out;
}

}  // namespace

std::vector<size_t> decimate_trajectory(const std::vector<formats::TrajectoryRow>& rows,
                                        const DecimateSettings& settings) {
  std::vector<double> t, x, y, th, v;
  std::vector<bool> forced(rows.size(), false);
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    t.push_back(r.t), x.push_back(r.x), y.push_back(r.y), th.push_back(r.theta), v.push_back(r.v);
    if (i == 0) continue;
    const auto& q = rows[i - 1];
    if (r.kind != q.kind || r.dir != q.dir || r.section != q.section || r.cut != q.cut) forced[i] = forced[i - 1] = true;
  }
  // x and y are held apart, each to tol/sqrt(2), so the error in the plane stays within tol.
  const double xy = settings.position_mm / std::sqrt(2.0);
  return decimate(t, {{&x, xy}, {&y, xy}, {&th, settings.heading_rad}, {&v, settings.speed_mm_s}}, forced);
}

ViewInput make_view_input(ViewPlan plan, const std::optional<formats::Trajectory>& trajectory,
                          std::optional<RunLog> run, const DecimateSettings& settings) {
  ViewInput in;
  in.plan = std::move(plan);
  if (trajectory) {
    in.has_trajectory = true;
    in.meta = trajectory->meta;
    in.trajectory_rows = trajectory->rows.size();
    add_section_times(in.plan.sections, trajectory->rows);
    match_links(in.plan.links, trajectory->rows);
    in.stops = find_stops(trajectory->rows);
    for (size_t i : decimate_trajectory(trajectory->rows, settings)) in.rows.push_back(trajectory->rows[i]);
  }
  if (run) in.run_samples = decimate_run(run->samples);
  in.run = std::move(run);
  return in;
}

ViewInput read_view_input(const std::string& plan_json_path, const std::optional<std::string>& run_log_path,
                          const DecimateSettings& settings) {
  ViewPlan plan = read_view_plan(plan_json_path);
  const std::string traj_path = exporters::plan_file_beside(plan_json_path, ".traj.csv");
  std::optional<formats::Trajectory> traj;
  std::vector<std::string> warnings;
  if (std::filesystem::exists(traj_path)) {
    traj = formats::read_trajectory(traj_path);
  } else {
    warnings.push_back("no trajectory " + std::filesystem::path(traj_path).filename().string() +
                       " beside the plan: the path, the slider and the cutting order are not shown");
  }
  std::optional<RunLog> run;
  if (run_log_path) {
    if (!traj) throw formats::InputError(*run_log_path, "", "a run can only be shown against its trajectory, and " + traj_path + " is missing");
    run = read_run_log(*run_log_path, *traj);
  }
  ViewInput in = make_view_input(std::move(plan), traj, std::move(run), settings);
  in.warnings = std::move(warnings);
  return in;
}

}  // namespace kerf::view
