// The figures of a run against its plan, from the matches (figures.hpp).
#include "diff/figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace kerf::diff {
namespace {

// Two consecutive rows within the coverage tolerance cover the plan between their matches
// unless their matches are further apart than this: a gap in the log (a lost pose) is not
// evidence that the run passed there. 10 mm is 20 Hz at 200 mm/s, above any feed.
constexpr double kCoverageGapMm = 10.0;
// Worst spots are at least this far apart (the larger of the two), so each marks its own place.
constexpr double kWorstMinSeparationMm = 10.0;
constexpr double kWorstSeparationFraction = 0.06;  // of the plan's bounding-box diagonal
constexpr double kP95 = 0.95;
constexpr double kP50 = 0.50;
constexpr double kP99 = 0.99;

enum class Measure { CrossTrack, AlongTrack, Heading };

double value_of(const Match& m, Measure what) {
  switch (what) {
    case Measure::CrossTrack: return m.cross_track;
    case Measure::AlongTrack: return m.lag;
    case Measure::Heading: return m.heading;
  }
  return 0.0;
}

// Figures of one measure over the matches named by idx, or all of them when idx is null
// (lag only where it counts).
ErrorFigures figures_of(const std::vector<Match>& matches, const std::vector<size_t>* idx, Measure what,
                        std::vector<double>& buffer) {
  buffer.clear();
  ErrorFigures f;
  double sum = 0.0, sum2 = 0.0;
  const size_t n_rows = idx ? idx->size() : matches.size();
  for (size_t k = 0; k < n_rows; ++k) {
    const Match& m = matches[idx ? (*idx)[k] : k];
    if (what == Measure::AlongTrack && !m.timed) continue;
    const double v = value_of(m, what);
    sum += v;
    sum2 += v * v;
    f.max = std::max(f.max, std::abs(v));
    buffer.push_back(std::abs(v));
  }
  f.rows = buffer.size();
  if (f.rows == 0) return f;
  const double n = static_cast<double>(f.rows);
  f.mean = sum / n;
  f.rms = std::sqrt(sum2 / n);
  f.p95 = quantile(buffer, kP95);
  return f;
}

ErrorSet error_set(const std::vector<Match>& matches, const std::vector<size_t>* idx, std::vector<double>& buffer) {
  return {figures_of(matches, idx, Measure::CrossTrack, buffer), figures_of(matches, idx, Measure::AlongTrack, buffer),
          figures_of(matches, idx, Measure::Heading, buffer)};
}

size_t kind_index(char kind) {
  for (size_t k = 0; k < kKinds.size(); ++k)
    if (kKinds[k] == kind) return k;
  return kKinds.size() - 1;
}

void group_figures(const PlanPath& plan, DiffResult& r) {
  std::vector<double> buffer;
  r.overall = error_set(r.matches, nullptr, buffer);
  // A group of every row (one section, one kind) has the overall figures: no second pass.
  const auto figures = [&](const std::vector<size_t>& idx) {
    return idx.size() == r.matches.size() ? r.overall : error_set(r.matches, &idx, buffer);
  };

  std::array<std::vector<size_t>, kKinds.size()> by_kind;
  std::vector<size_t> forward, reverse;
  std::map<int, std::vector<size_t>> by_section;
  for (size_t i = 0; i < r.matches.size(); ++i) {
    const size_t seg = r.matches[i].segment;
    by_kind[kind_index(plan.kind(seg))].push_back(i);
    if (plan.dir(seg) > 0) forward.push_back(i);
    if (plan.dir(seg) < 0) reverse.push_back(i);
    if (plan.section(seg) >= 0) by_section[plan.section(seg)].push_back(i);
  }
  for (size_t k = 0; k < kKinds.size(); ++k)
    if (!by_kind[k].empty()) r.kinds.push_back({kKinds[k], figures(by_kind[k])});
  r.forward = figures(forward);
  r.reverse = figures(reverse);
  for (const auto& [id, idx] : by_section) r.sections.push_back({id, plan.kind(r.matches[idx.front()].segment), figures(idx)});
}

std::optional<RadialFigures> radial_figures(const PlanPath& plan, const Log& log, const std::vector<Match>& matches) {
  std::vector<XY> cutting;
  for (const auto& row : plan.rows())
    if (row.kind != 'L') cutting.push_back({row.x, row.y});
  const auto circle = as_one_circle(cutting, kCircleToleranceMm);
  if (!circle) return std::nullopt;
  RadialFigures f;
  f.circle = *circle;
  std::vector<double> values;
  double sum = 0.0, sum2 = 0.0;
  for (const Match& m : matches) {
    if (plan.kind(m.segment) == 'L') continue;
    const LogRow& row = log.rows[m.log_row];
    const double e = std::hypot(row.x - circle->cx, row.y - circle->cy) - circle->radius;
    sum += e;
    sum2 += e * e;
    f.error.max = std::max(f.error.max, std::abs(e));
    values.push_back(std::abs(e));
  }
  f.error.rows = values.size();
  if (values.empty()) return f;
  const double n = static_cast<double>(values.size());
  f.error.mean = sum / n;
  f.error.rms = std::sqrt(sum2 / n);
  f.error.p95 = quantile(values, kP95);
  return f;
}

// The union of spans that arrive nearly in order (the matcher's progress only moves forward):
// each is merged on arrival, and only one that reaches back before the last merged span is
// set aside, to be sorted in at the end. Memory follows the gaps, not the rows.
class SpanUnion {
 public:
  void add(double a, double b) {
    if (merged_.empty() || a > merged_.back().second) {
      merged_.emplace_back(a, b);
    } else if (a >= merged_.back().first) {
      merged_.back().second = std::max(merged_.back().second, b);
    } else {
      stray_.emplace_back(a, b);
    }
  }
  // Length of the union within [lo, hi].
  double length(double lo, double hi) {
    merged_.insert(merged_.end(), stray_.begin(), stray_.end());
    if (!stray_.empty()) std::sort(merged_.begin(), merged_.end());
    double total = 0.0, end = lo;
    for (const auto& [a0, b0] : merged_) {
      const double a = std::clamp(a0, lo, hi), b = std::clamp(b0, lo, hi);
      if (b <= end) continue;
      total += b - std::max(a, end);
      end = b;
    }
    return total;
  }

 private:
  std::vector<std::pair<double, double>> merged_, stray_;
};

// Covered plan travel: the union of the stretches the run passed within the tolerance of.
CoverageFigures coverage_figures(const PlanPath& plan, const std::vector<Match>& matches, double tol) {
  CoverageFigures c;
  c.tolerance_mm = tol;
  c.planned_mm = plan.length();
  SpanUnion spans;
  for (size_t i = 0; i < matches.size(); ++i) {
    const Match& m = matches[i];
    c.reached_mm = std::max(c.reached_mm, m.progress);
    const double e = std::abs(m.cross_track);
    if (e > tol) continue;
    const double w = std::sqrt(tol * tol - e * e);
    if (i > 0) {
      const Match& prev = matches[i - 1];
      const double step = m.progress - prev.progress;
      if (std::abs(prev.cross_track) <= tol && step > 0.0 && step <= kCoverageGapMm) spans.add(prev.progress, m.progress);
    }
    spans.add(m.progress - w, m.progress + w);
  }
  c.covered_mm = spans.length(0.0, c.planned_mm);
  c.fraction = c.planned_mm > 0.0 ? c.covered_mm / c.planned_mm : 0.0;
  return c;
}

TimeFigures time_figures(const PlanPath& plan, const Log& log, const std::vector<Match>& matches) {
  TimeFigures t;
  t.plan_s = plan.duration();
  if (!log.rows.empty()) t.log_span_s = log.rows.back().t - log.rows.front().t;
  const auto first = std::find_if(matches.begin(), matches.end(), [](const Match& m) { return m.timed; });
  if (first == matches.end()) return t;
  const auto last = std::find_if(matches.rbegin(), matches.rend(), [](const Match& m) { return m.timed; });
  t.run_s = log.rows[last->log_row].t - log.rows[first->log_row].t;
  // Departing and arriving are decided kDepartMm into and before the ends of the plan: count
  // the plan's own time for those ends, so a run on time takes the plan's time.
  t.run_s += first->plan_t - plan.row(0).t;
  t.arrived = std::any_of(matches.begin(), matches.end(),
                          [&](const Match& m) { return m.progress >= plan.length() - kDepartMm; });
  if (t.arrived) t.run_s += plan.rows().back().t - last->plan_t;
  return t;
}

RunFigures run_figures(const Log& log) {
  RunFigures f;
  std::vector<double> solves;
  for (const LogRow& row : log.rows) {
    ++f.statuses[static_cast<size_t>(row.status)];
    const bool solved = row.status == RunStatus::Ok || row.status == RunStatus::SolveFailed;
    if (solved && std::isfinite(row.solve_ms)) solves.push_back(row.solve_ms);
  }
  f.stops = log.stops;
  f.solves = solves.size();
  if (!solves.empty()) {
    f.solve_p50_ms = quantile(solves, kP50);
    f.solve_p99_ms = quantile(solves, kP99);
  }
  return f;
}

double separation(const PlanPath& plan) {
  double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY;
  for (const auto& row : plan.rows()) {
    xmin = std::min(xmin, row.x);
    xmax = std::max(xmax, row.x);
    ymin = std::min(ymin, row.y);
    ymax = std::max(ymax, row.y);
  }
  return std::max(kWorstMinSeparationMm, kWorstSeparationFraction * std::hypot(xmax - xmin, ymax - ymin));
}

// Greedy: the largest |cross-track| not near a spot already taken, n times over. n scans of
// the rows cost less than sorting a long run's rows, and n is small.
std::vector<WorstSpot> worst_spots(const PlanPath& plan, const Log& log, const std::vector<Match>& matches, size_t n) {
  const double sep = separation(plan);
  std::vector<WorstSpot> out;
  while (out.size() < n) {
    const Match* best = nullptr;
    for (const Match& m : matches) {
      if (best && std::abs(m.cross_track) <= std::abs(best->cross_track)) continue;
      const LogRow& row = log.rows[m.log_row];
      const bool near = std::any_of(out.begin(), out.end(), [&](const WorstSpot& w) {
        return std::hypot(w.x - row.x, w.y - row.y) < sep;
      });
      if (!near) best = &m;
    }
    if (!best || best->cross_track == 0.0) break;
    const LogRow& row = log.rows[best->log_row];
    const PathPoint q = plan.point(best->segment, best->u);
    out.push_back({static_cast<size_t>(best - matches.data()), row.t, best->plan_t, row.x, row.y, q.x, q.y,
                   best->cross_track, plan.section(best->segment), plan.kind(best->segment), plan.dir(best->segment)});
  }
  return out;
}

}  // namespace

double quantile(std::vector<double>& values, double p) {
  if (values.empty()) return 0.0;
  const double pos = p * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(lo), values.end());
  const double a = values[lo];
  if (lo + 1 >= values.size()) return a;
  const double b = *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo) + 1, values.end());
  return a + (pos - static_cast<double>(lo)) * (b - a);
}

DiffResult diff(const PlanPath& plan, const Log& log, const DiffOptions& options) {
  DiffResult r;
  r.log_rows = log.rows.size();
  r.warnings = log.warnings;
  r.matches = match_log(plan, log, options.match);
  r.matched_rows = r.matches.size();
  if (r.log_rows > r.matched_rows)
    r.warnings.push_back(std::to_string(r.log_rows - r.matched_rows) + " of " + std::to_string(r.log_rows) +
                         " rows have no pose and are not matched");
  if (r.matches.empty()) r.warnings.push_back(log.path + ": no row with a pose: nothing to compare");
  group_figures(plan, r);
  r.radial = radial_figures(plan, log, r.matches);
  r.coverage = coverage_figures(plan, r.matches, options.coverage_tolerance_mm);
  r.time = time_figures(plan, log, r.matches);
  if (log.kind == LogKind::Run) r.run = run_figures(log);
  r.worst = worst_spots(plan, log, r.matches, options.worst_spots);
  return r;
}

}  // namespace kerf::diff
