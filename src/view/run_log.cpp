#include "view/run_log.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "diff/match.hpp"
#include "formats/input_error.hpp"
#include "formats/run_log.hpp"

namespace kerf::view {
namespace {

// The index of a status word in log.statuses, added on first sight.
int status_index(RunLog& log, const char* word) {
  const auto it = std::find(log.statuses.begin(), log.statuses.end(), word);
  if (it != log.statuses.end()) return static_cast<int>(it - log.statuses.begin());
  log.statuses.emplace_back(word);
  return static_cast<int>(log.statuses.size() - 1);
}

// A row the page can draw: kerf-run logs NaN for the pose (and so the cross-track) before the
// first pose arrives, and such rows have nothing to place.
bool drawable(const formats::LogRow& r, formats::LogKind kind) {
  const bool pose = std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.theta);
  if (kind == formats::LogKind::Truth) return pose;
  return pose && std::isfinite(r.x_ref) && std::isfinite(r.y_ref) && std::isfinite(r.theta_ref) &&
         std::isfinite(r.cross_track);
}

RunSample sample(RunLog& log, const formats::LogRow& r, formats::LogKind kind) {
  RunSample s;
  s.t = r.t;
  s.x = r.x, s.y = r.y, s.theta = r.theta;
  if (kind == formats::LogKind::Run) {
    s.has_ref = true;
    s.x_ref = r.x_ref, s.y_ref = r.y_ref, s.theta_ref = r.theta_ref;
    s.cross_track = r.cross_track;
    s.progress = r.progress;  // NaN without the column: measured against the plan below
    s.status = status_index(log, formats::status_name(r.status));
  } else {
    s.progress = NAN;
    s.status = status_index(log, formats::mode_name(r.mode));
  }
  return s;
}

// Truth logs (and run logs without `progress`): what the log does not carry is measured with
// kerf diff's matcher (diff/match.hpp), so the page and kerf diff agree on where the robot was.
// `rows[i]` is the index in `source` of samples[i]. Progress never goes back on the page.
void measure_against(RunLog& log, const formats::Log& source, const std::vector<size_t>& rows,
                     const formats::Trajectory& plan) {
  const bool has_progress = std::none_of(log.samples.begin(), log.samples.end(),
                                         [](const RunSample& s) { return std::isnan(s.progress); });
  if (log.kind == RunLogKind::KerfRun && has_progress) return;
  std::vector<const diff::Match*> match_of(source.rows.size(), nullptr);
  std::vector<diff::Match> matches;
  if (plan.rows.size() >= 2) {  // a shorter plan has no path: nothing to measure against
    const diff::PlanPath path(plan, log.file);
    matches = diff::match_log(path, source);
    for (const diff::Match& m : matches) match_of[m.log_row] = &m;
  }
  double progress = 0.0;
  for (size_t i = 0; i < log.samples.size(); ++i) {
    RunSample& s = log.samples[i];
    if (const diff::Match* m = match_of[rows[i]]) {
      if (log.kind == RunLogKind::SimTruth) s.cross_track = m->cross_track;
      progress = std::max(progress, m->plan_t);
    }
    if (std::isnan(s.progress)) s.progress = progress;
  }
}

void find_worst(RunLog& log) {
  std::vector<size_t> order(log.samples.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::abs(log.samples[a].cross_track) > std::abs(log.samples[b].cross_track);
  });
  for (size_t i : order) {
    if (log.worst.size() >= kWorstSpots) break;
    const RunSample& s = log.samples[i];
    const bool near_listed = std::any_of(log.worst.begin(), log.worst.end(), [&](const WorstSpot& w) {
      return std::abs(w.progress - s.progress) < kWorstSeparation;
    });
    if (!near_listed) log.worst.push_back({s.t, s.progress, {s.x, s.y}, s.cross_track});
  }
}

}  // namespace

RunLog read_run_log(const std::string& path, const formats::Trajectory& plan) {
  const formats::Log source = formats::read_log(path);
  RunLog log;
  log.file = path;
  log.kind = source.kind == formats::LogKind::Run ? RunLogKind::KerfRun : RunLogKind::SimTruth;
  if (!source.stops.empty()) {
    const formats::StopNote& stop = source.stops.back();
    log.stopped = stop.message.empty() ? stop.reason : stop.reason + ": " + stop.message;
  }
  std::vector<size_t> rows;  // the source row of each sample
  for (size_t i = 0; i < source.rows.size(); ++i)
    if (drawable(source.rows[i], source.kind)) {
      log.samples.push_back(sample(log, source.rows[i], source.kind));
      rows.push_back(i);
    }
  if (log.samples.empty()) throw formats::InputError(path, "", "no rows: the run logged nothing");
  measure_against(log, source, rows, plan);
  find_worst(log);
  return log;
}

}  // namespace kerf::view
