#include "view/run_log.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "formats/input_error.hpp"

namespace kerf::view {
namespace {

constexpr double kGridCell = 25.0;       // mm: a few segments per cell at the planner's 0.05 s rows
// Choosing among the visits of one place: a foot's cost is its distance plus this much per
// second between its time and the previous pose's. Well below the feed (26.6 mm/s), so on one
// visit the nearest foot wins; a second visit 40 s later costs 20 mm more.
constexpr double kTimeWeight = 0.5;  // mm per s
constexpr double kSamePass = 0.5;    // s: feet closer in time than this are on one visit
constexpr std::string_view kStopped = "# stopped ";  // the run log's last comment

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The planned path as segments in a uniform grid, for the nearest point of a pose.
class PathGrid {
 public:
  explicit PathGrid(const std::vector<formats::TrajectoryRow>& rows) : rows_(rows) {
    for (size_t i = 0; i + 1 < rows.size(); ++i) {
      const auto [c0, r0] = cell(rows[i].x, rows[i].y);
      const auto [c1, r1] = cell(rows[i + 1].x, rows[i + 1].y);
      for (long c = std::min(c0, c1); c <= std::max(c0, c1); ++c)
        for (long r = std::min(r0, r1); r <= std::max(r0, r1); ++r) cells_[key(c, r)].push_back(i);
    }
  }

  struct Foot {
    double distance = HUGE_VAL, signed_distance = 0.0, t = 0.0;
  };

  // The nearest foot, preferring among those nearly as near the one whose time is closest to
  // `hint` (so a retraced kerf keeps the time of the pass being run).
  std::optional<Foot> nearest(Xy p, double hint) const {
    if (rows_.size() < 2) return std::nullopt;
    std::vector<Foot> feet;
    for (long reach = 1; reach < kMaxReach && feet.empty(); reach *= 2) feet = feet_within(p, reach);
    if (feet.empty()) return std::nullopt;
    // The pass: near, and near in time to the hint, so a place the path visits twice (a
    // corner before and after a turn in waste, a retraced kerf) keeps the visit being run.
    const Foot* pass = nullptr;
    auto cost = [hint](const Foot& f) { return f.distance + kTimeWeight * std::abs(f.t - hint); };
    for (const Foot& f : feet)
      if (!pass || cost(f) < cost(*pass)) pass = &f;
    // On that pass, the nearest foot: the time penalty must not bias where on it the pose is.
    const Foot* pick = pass;
    for (const Foot& f : feet)
      if (std::abs(f.t - pass->t) <= kSamePass && f.distance < pick->distance) pick = &f;
    return *pick;
  }

 private:
  static constexpr long kMaxReach = 1 << 12;  // cells: beyond 100 m the pose is not on this plan

  std::pair<long, long> cell(double x, double y) const {
    return {static_cast<long>(std::floor(x / kGridCell)), static_cast<long>(std::floor(y / kGridCell))};
  }
  static long long key(long c, long r) { return (static_cast<long long>(c) << 32) ^ (r & 0xffffffffLL); }

  std::vector<Foot> feet_within(Xy p, long reach) const {
    std::vector<Foot> out;
    const auto [c, r] = cell(p.x, p.y);
    for (long dc = -reach; dc <= reach; ++dc)
      for (long dr = -reach; dr <= reach; ++dr) {
        const auto it = cells_.find(key(c + dc, r + dr));
        if (it == cells_.end()) continue;
        for (size_t i : it->second) out.push_back(foot(p, i));
      }
    return out;
  }

  Foot foot(Xy p, size_t i) const {
    const formats::TrajectoryRow& a = rows_[i];
    const formats::TrajectoryRow& b = rows_[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double u = len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double fx = a.x + u * dx, fy = a.y + u * dy;
    const double theta = a.theta + u * (b.theta - a.theta);
    Foot f;
    f.distance = std::hypot(p.x - fx, p.y - fy);
    // Left of the blade's heading is positive, as in kerf-run's cross_track column.
    f.signed_distance = (p.x - fx) * -std::sin(theta) + (p.y - fy) * std::cos(theta);
    f.t = a.t + u * (b.t - a.t);
    return f;
  }

  const std::vector<formats::TrajectoryRow>& rows_;
  std::unordered_map<long long, std::vector<size_t>> cells_;
};

struct Columns {
  std::map<std::string, size_t> index;
  std::optional<size_t> find(const std::string& name) const {
    const auto it = index.find(name);
    return it == index.end() ? std::nullopt : std::optional<size_t>(it->second);
  }
};

class LogParser {
 public:
  LogParser(std::string path, RunLog& log) : path_(std::move(path)), log_(log) {}

  [[noreturn]] void fail(size_t line, const std::string& reason) const {
    throw formats::InputError(path_, "line " + std::to_string(line), reason);
  }

  void header(const std::string& line, size_t number) {
    const std::vector<std::string> names = split(line);
    for (size_t i = 0; i < names.size(); ++i) cols_.index[names[i]] = i;
    const bool run = cols_.find("x_ref") && cols_.find("cross_track");
    log_.kind = run ? RunLogKind::KerfRun : RunLogKind::SimTruth;
    for (const char* need : {"t", "x", "y", "theta"})
      if (!cols_.find(need)) fail(number, std::string("no column '") + need + "': neither a kerf-run log nor a kerf-sim truth log");
    width_ = names.size();
  }

  void row(const std::string& line, size_t number) {
    const std::vector<std::string> cells = split(line);
    if (cells.size() != width_) fail(number, "has " + std::to_string(cells.size()) + " fields, the header " + std::to_string(width_));
    RunSample s;
    s.t = number_at(cells, "t", number);
    s.x = number_at(cells, "x", number);
    s.y = number_at(cells, "y", number);
    s.theta = number_at(cells, "theta", number);
    if (log_.kind == RunLogKind::KerfRun) {
      s.has_ref = true;
      s.x_ref = number_at(cells, "x_ref", number);
      s.y_ref = number_at(cells, "y_ref", number);
      s.theta_ref = cols_.find("theta_ref") ? number_at(cells, "theta_ref", number) : s.theta;
      s.cross_track = number_at(cells, "cross_track", number);
      s.progress = cols_.find("progress") ? number_at(cells, "progress", number) : NAN;
    } else {
      s.progress = NAN;
    }
    const std::optional<size_t> st = cols_.find(log_.kind == RunLogKind::KerfRun ? "status" : "mode");
    s.status = st ? status_index(cells[*st]) : status_index("ok");
    log_.samples.push_back(s);
  }

  bool has_header() const { return width_ > 0; }

 private:
  double number_at(const std::vector<std::string>& cells, const char* name, size_t line) const {
    const std::string& text = cells[*cols_.find(name)];
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
      fail(line, std::string("'") + name + "' is not a finite number: '" + text + "'");
    return v;
  }

  int status_index(const std::string& word) {
    const auto it = std::find(log_.statuses.begin(), log_.statuses.end(), word);
    if (it != log_.statuses.end()) return static_cast<int>(it - log_.statuses.begin());
    log_.statuses.push_back(word);
    return static_cast<int>(log_.statuses.size() - 1);
  }

  std::string path_;
  RunLog& log_;
  Columns cols_;
  size_t width_ = 0;
};

// Truth logs (and run logs without `progress`): measure what the log does not carry.
void measure_against(RunLog& log, const formats::Trajectory& plan) {
  const PathGrid grid(plan.rows);
  double progress = 0.0;
  const bool has_progress = std::none_of(log.samples.begin(), log.samples.end(),
                                         [](const RunSample& s) { return std::isnan(s.progress); });
  if (log.kind == RunLogKind::KerfRun && has_progress) return;
  for (RunSample& s : log.samples) {
    const std::optional<PathGrid::Foot> f = grid.nearest({s.x, s.y}, progress);
    if (f) {
      if (log.kind == RunLogKind::SimTruth) s.cross_track = f->signed_distance;
      progress = std::max(progress, f->t);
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
  std::ifstream in(path);
  if (!in) throw formats::InputError(path, "", "cannot open");
  RunLog log;
  log.file = path;
  LogParser parser(path, log);
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.rfind(kStopped, 0) == 0) log.stopped = line.substr(kStopped.size());
      continue;
    }
    if (!parser.has_header()) parser.header(line, number);
    else parser.row(line, number);
  }
  if (!parser.has_header()) throw formats::InputError(path, "", "no header line: not a run log");
  if (log.samples.empty()) throw formats::InputError(path, "", "no rows: the run logged nothing");
  measure_against(log, plan);
  find_worst(log);
  return log;
}

}  // namespace kerf::view
