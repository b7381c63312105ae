// Test helper: a plan timed into a trajectory and checked against its outline as `kerf check`
// does, the stretches the plan reports unreachable allowed. The checker shares no code with
// the planner; this only hands one to the other.
#pragma once

#include <string>
#include <vector>

#include "check/check.hpp"
#include "planner/plan.hpp"
#include "timing/timing.hpp"

namespace kerf::test {

inline check::CheckReport time_and_check(const planner::Plan& plan, const geometry::Outline& outline,
                                         const std::string& source) {
  formats::TrajectoryMeta meta;
  meta.source = source;
  meta.kerf_version = "test";
  std::vector<geometry::Polyline> unreachable;
  for (const auto& u : plan.unreachable) unreachable.push_back(u.points);
  return check::check_trajectory(timing::time_plan(plan, {}, meta), outline, unreachable, {});
}

}  // namespace kerf::test
