#include "planner/validate.hpp"

#include <set>
#include <string>

#include "geometry/invariant.hpp"

namespace kerf::planner {

void validate_sections(const LoopSections& secs, double curve_length, double rmin) {
  const auto& smp = secs.samples;
  const size_t n = smp.size();
  KERF_ASSERT(n > 0 && secs.step > 0, "a loop has samples and a step");
  for (size_t k = 0; k < n; ++k) {
    const std::string at = "sample " + std::to_string(k);
    KERF_ASSERT(smp[k].s >= 0 && smp[k].s < curve_length, at + " lies on the loop");
    KERF_ASSERT(k == 0 || smp[k].s > smp[k - 1].s, at + " comes after the one before");
    const bool on = smp[k].type == SectionType::O || smp[k].type == SectionType::C;
    KERF_ASSERT(on == smp[k].on_closure, at + ": O and C exactly on the closure");
    KERF_ASSERT(!on || std::abs(geometry::distance(smp[k].disc_centre, smp[k].p) - 2.0 * rmin) <= 1e-6 * rmin,
                at + ": its closure disc touches it");
  }
  std::vector<int> seen(n, 0);
  size_t expected_first = secs.runs.empty() ? 0 : secs.runs.front().first;
  for (const LoopSections::Run& run : secs.runs) {
    KERF_ASSERT(run.first == expected_first, "runs follow each other round the loop");
    for (size_t k = run.first;; k = (k + 1) % n) {
      ++seen[k];
      KERF_ASSERT(smp[k].type == run.type, "a run holds samples of its own type");
      if (k == run.last || seen[k] > 1) break;
    }
    expected_first = (run.last + 1) % n;
  }
  for (size_t k = 0; k < n; ++k) KERF_ASSERT(seen[k] == 1, "sample " + std::to_string(k) + " is in exactly one run");
}

void validate_plan(const Plan& plan) {
  const int sections = static_cast<int>(plan.sections.size());
  for (size_t i = 0; i < plan.path.size(); ++i) {
    const PathRun& r = plan.path[i];
    const std::string at = "path run " + std::to_string(i);
    KERF_ASSERT(r.direction == 1 || r.direction == -1, at + " goes forwards or backwards");
    KERF_ASSERT(r.points.size() >= 2, at + " moves");
    KERF_ASSERT(r.kind == MoveKind::Link ? r.section == -1 : r.section >= 0 && r.section < sections,
                at + ": links have no section, cuts a real one");
    if (i > 0 && plan.path[i - 1].cut == r.cut)
      KERF_ASSERT(geometry::distance(plan.path[i - 1].points.back().pose.p, r.points.front().pose.p) <= 1e-9,
                  at + " starts where the run before it ends");
  }
  std::set<int> orders;
  for (const Section& s : plan.sections)
    if (s.order >= 0) KERF_ASSERT(orders.insert(s.order).second, "section " + std::to_string(s.id) + "'s order is its own");
  for (const Link& l : plan.links) KERF_ASSERT(l.kind != LinkKind::Direct, "listed links move the blade");
}

}  // namespace kerf::planner
