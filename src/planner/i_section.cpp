#include "planner/i_section.hpp"

#include <cmath>
#include <numbers>

#include "geometry/invariant.hpp"

namespace kerf::planner {

BranchAnchor Tail::anchor(const LoopCutter& cut) const {
  BranchAnchor a;
  for (size_t k : samples) a.poses.push_back(cut.pose_of(k, dir));
  return a;
}

bool cut_i_section(LoopCutter& cut, const Tail& tail) {
  if (tail.samples.empty()) return true;
  PathBuilder& path = cut.path();
  const geometry::Pose start = cut.pose_of(tail.samples.front(), tail.dir);
  const bool there = geometry::distance(path.pose().p, start.p) <= 1e-9 &&
                     std::abs(std::remainder(path.pose().theta - start.theta, 2 * std::numbers::pi)) <= 1e-9;
  if (!there) {
    const size_t k0 = tail.samples.front();
    if (!cut.link(start, move_kind(cut.sample(k0).type), cut.section_of(k0))) return false;
  }
  // Everything pushed on the kerf stack from here on is retraced at the end.
  const size_t base = path.kerf_stack().size() - 1;
  auto branches_at = [&](size_t pos) {
    auto it = tail.branches.find(pos);
    if (it == tail.branches.end()) return;
    for (const Branch& b : it->second) cut_branch(cut, b);
  };
  branches_at(0);
  for (size_t i = 1; i < tail.samples.size(); ++i) {
    cut.step_to(tail.samples[i], tail.dir);
    branches_at(i);
  }
  cut.retrace_from(base);
  KERF_ASSERT(cut.at(start), "a dead end is backed out of to where it was entered");
  return true;
}

}  // namespace kerf::planner
