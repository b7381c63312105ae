#include "planner/i_section.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "geometry/invariant.hpp"

namespace kerf::planner {
namespace {

// Where along its kerf a branch ends: cut_branch cuts the sub-branches on the way out, so
// the end of the legs is the last point it reaches before backing out.
double reach_of(const Branch& b) {
  double len = 0.0;
  for (const DubinsPath& leg : b.legs) len += leg.length;
  return len;
}

// The branch (position in the tail, index among the branches there) whose end lies farthest
// from the tail's start along the kerf, if it lies farther than the tail's own end. Taken
// last, it is the only retrace left when the cut ends in this dead end (the blade is lifted
// there, so the trailing back-out is dropped); if the blade goes on, the order costs nothing,
// since every leg is cut once and retraced once either way.
std::optional<std::pair<size_t, size_t>> farthest_branch(const LoopCutter& cut, const Tail& tail) {
  std::vector<double> arc(tail.samples.size(), 0.0);
  for (size_t i = 1; i < tail.samples.size(); ++i)
    arc[i] = arc[i - 1] + geometry::distance(cut.sample(tail.samples[i - 1]).p, cut.sample(tail.samples[i]).p);
  std::optional<std::pair<size_t, size_t>> best;
  double best_reach = arc.back();
  for (const auto& [pos, list] : tail.branches)
    for (size_t j = 0; j < list.size(); ++j) {
      const double along = arc[pos] + reach_of(list[j]);
      if (along > best_reach) {
        best_reach = along;
        best = std::make_pair(pos, j);
      }
    }
  return best;
}

}  // namespace

BranchAnchor Tail::anchor(const LoopCutter& cut) const {
  BranchAnchor a;
  for (size_t k : samples) a.poses.push_back(cut.pose_of(k, dir));
  return a;
}

bool cut_i_section(LoopCutter& cut, const Tail& tail, DeadEndExit exit) {
  if (tail.samples.empty()) return true;
  PathBuilder& path = cut.path();
  const geometry::Pose start = cut.pose_of(tail.samples.front(), tail.dir);
  const bool there = geometry::distance(path.pose().p, start.p) <= 1e-9 &&
                     std::abs(std::remainder(path.pose().theta - start.theta, 2 * std::numbers::pi)) <= 1e-9;
  if (!there) {
    const size_t k0 = tail.samples.front();
    if (!cut.link(start, move_kind(cut.sample(k0).type), cut.section_of(k0))) return false;
  }
  const bool stay = exit == DeadEndExit::Stay;
  const std::optional<std::pair<size_t, size_t>> last =
      stay ? std::nullopt : farthest_branch(cut, tail);
  // Where each of the tail's samples sits on the kerf stack: what is pushed after it is
  // retraced before the blade is back there.
  std::vector<size_t> at_stack(tail.samples.size(), 0);
  auto branches_at = [&](size_t pos) {
    at_stack[pos] = path.kerf_stack().size() - 1;
    auto it = tail.branches.find(pos);
    if (it == tail.branches.end()) return;
    for (size_t j = 0; j < it->second.size(); ++j)
      if (!last || *last != std::make_pair(pos, j)) cut_branch(cut, it->second[j]);
  };
  branches_at(0);
  for (size_t i = 1; i < tail.samples.size(); ++i) {
    cut.step_to(tail.samples[i], tail.dir);
    branches_at(i);
  }
  if (stay) return true;
  if (last) {
    cut.retrace_from(at_stack[last->first]);
    cut_branch(cut, tail.branches.at(last->first)[last->second]);
  }
  cut.retrace_from(at_stack[0]);
  KERF_ASSERT(cut.at(start), "a dead end is backed out of to where it was entered");
  return true;
}

}  // namespace kerf::planner
