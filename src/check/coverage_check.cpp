// Check (5): every sample of the target curve L (the kerf line, found by the checker itself:
// kerf_line.hpp) within the tolerance of the path, unless near a reported unreachable stretch.
#include <algorithm>
#include <cmath>

#include "check/check_context.hpp"
#include "check/kerf_line.hpp"
#include "check/segment_grid.hpp"

namespace kerf::check::detail {
namespace {

enum class SampleState { Uncovered, Covered, Excluded };  // Excluded: near unreachable, not covered

// The path's cut moves (a lone row counts as a point).
SegmentGrid path_grid(const Context& c) {
  std::vector<Segment> path;
  double total = 0.0;
  for (size_t i = 0; i < c.steps.size(); ++i) {
    if (c.steps[i].lifted) continue;
    path.push_back({at(c.rows[i]), at(c.rows[i + 1])});
    total += c.steps[i].length;
  }
  if (c.rows.size() == 1) path.push_back({at(c.rows[0]), at(c.rows[0])});
  return SegmentGrid(path, std::max(total / static_cast<double>(std::max<size_t>(path.size(), 1)), 0.5));
}

SegmentGrid unreachable_grid(const std::vector<geometry::Polyline>& unreachable) {
  std::vector<Segment> un;
  for (const geometry::Polyline& pl : unreachable) {
    if (pl.size() == 1) un.push_back({pl[0], pl[0]});
    for (size_t k = 0; k + 1 < pl.size(); ++k) un.push_back({pl[k], pl[k + 1]});
  }
  return SegmentGrid(un, 1.0);
}

// One uncovered stretch: samples first .. first + len - 1 (cyclically) of loop `loop`.
void stretch(Context& c, size_t loop, const std::vector<KerfLineSample>& q, size_t first, size_t len) {
  const size_t n = q.size();
  double length = 0.0;
  for (size_t k = 0; k < len; ++k) length += q[(first + k) % n].weight;
  const Point mid = q[(first + len / 2) % n].p;
  const Point from = q[first].p, to = q[(first + len - 1) % n].p;
  Coverage& cov = c.rep.coverage;
  ++cov.uncovered_stretches;
  if (length > cov.longest_uncovered) {
    cov.longest_uncovered = length;
    cov.longest_at = mid;
  }
  Violation v;
  v.kind = ViolationKind::Uncovered;
  v.x = mid.x;
  v.y = mid.y;
  v.amount = length;
  v.limit = 0.0;
  v.samples = len;
  v.message = fmt("%.3f mm of the target curve (loop %zu, from (%.3f, %.3f) to (%.3f, %.3f)) is farther than %.2f mm "
                  "from the path",
                  length, loop, from.x, from.y, to.x, to.y, c.tol.coverage_distance);
  c.rec.add_whole(std::move(v), len);
}

// Uncovered stretches of one loop, cyclically: starts after a sample that is not uncovered.
void stretches(Context& c, size_t loop, const std::vector<KerfLineSample>& q, const std::vector<SampleState>& state) {
  const size_t n = q.size();
  size_t start = 0;
  while (start < n && state[start] == SampleState::Uncovered) ++start;
  if (start == n) {
    stretch(c, loop, q, 0, n);
    return;
  }
  for (size_t k = 1; k <= n; ++k) {
    const size_t idx = (start + k) % n;
    if (state[idx] != SampleState::Uncovered) continue;
    size_t len = 0;
    while (len < n && state[(idx + len) % n] == SampleState::Uncovered) ++len;
    stretch(c, loop, q, idx, len);
    k += len;
  }
}

}  // namespace

void check_coverage(Context& c, const Material& material, const geometry::Outline& target,
                    const std::vector<geometry::Polyline>& unreachable) {
  const auto L = kerf_line(target, material, 0.5 * c.rep.kerf, c.tol.coverage_step);
  const SegmentGrid pgrid = path_grid(c), ugrid = unreachable_grid(unreachable);
  const double cd = c.tol.coverage_distance, ud = c.tol.unreachable_distance;
  Coverage& cov = c.rep.coverage;
  double covered_reachable = 0.0;
  for (size_t li = 0; li < L.size(); ++li) {
    const std::vector<KerfLineSample>& q = L[li];
    const size_t n = q.size();
    if (n == 0) continue;
    std::vector<SampleState> state(n);
    for (size_t k = 0; k < n; ++k) {
      const double w = q[k].weight;
      const bool covered = pgrid.nearest(q[k].p, cd).has_value();
      const bool excluded = !ugrid.empty() && ugrid.nearest(q[k].p, ud).has_value();
      state[k] = covered ? SampleState::Covered : excluded ? SampleState::Excluded : SampleState::Uncovered;
      cov.target_length += w;
      if (covered) cov.covered_length += w;
      if (excluded) cov.excluded_length += w;
      if (covered && !excluded) covered_reachable += w;
    }
    cov.samples += n;
    c.rep.checked[static_cast<size_t>(Check::Coverage)] += n;
    stretches(c, li, q, state);
  }
  const double reachable = cov.target_length - cov.excluded_length;
  cov.fraction = reachable > 0.0 ? covered_reachable / reachable : 1.0;
  cov.fraction_of_all = cov.target_length > 0.0 ? cov.covered_length / cov.target_length : 1.0;
}

}  // namespace kerf::check::detail
