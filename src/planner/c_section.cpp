#include "planner/c_section.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/invariant.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {

using geometry::Point;
using geometry::Pose;

std::vector<Touch> c_section_touches(const std::vector<Sample>& run, int dir, const Pose& current,
                                     const WasteMap& waste, double cover, double max_half) {
  std::vector<Touch> touches;
  std::optional<std::pair<Pose, double>> line = std::make_pair(current, 0.0);  // last straight touch, half-length
  for (const Sample& s : run) {
    const Pose at = leaving_pose(s, dir);
    if (s.corner) {
      touches.push_back({arriving_pose(s, dir), at, true});
      line.reset();
      continue;
    }
    if (line) {
      // Already within cover of the last straight touch: nothing to do here.
      const Point lt{std::cos(line->first.theta), std::sin(line->first.theta)};
      const Point d = s.p - line->first.p;
      const double along = geometry::dot(lt, d);
      if (std::abs(geometry::cross(lt, d)) <= cover && along <= line->second + 1e-9 && along >= -line->second - 1e-9)
        continue;
    }
    const Point t{std::cos(at.theta), std::sin(at.theta)};
    const double r = 1.0 / std::max(std::abs(s.kappa), 1e-9);
    double half = std::min(std::sqrt(2.0 * r * cover), max_half);
    while (half > 1e-3 && !waste.segment_in_waste(s.p - half * t, s.p + half * t)) half *= 0.5;
    if (half <= 1e-3) half = 0.0;
    touches.push_back({{s.p - half * t, at.theta}, {s.p + half * t, at.theta}, false});
    line = std::make_pair(at, half);
  }
  return touches;
}

bool cut_c_section(LoopCutter& cut, const std::vector<size_t>& cs, std::optional<size_t> next, int dir) {
  std::vector<Sample> run;
  for (size_t k : cs) run.push_back(cut.sample(k));
  PathBuilder& path = cut.path();
  const double cover = tuning::kCoverAim * cut.config().coverage_tol;
  const std::vector<Touch> touches =
      c_section_touches(run, dir, path.pose(), cut.waste(), cover, tuning::kTouchHalfSteps * cut.step());
  const int sec = cut.section_of(cs.front());
  cut.mark(sec, dir);
  for (const Touch& tch : touches) {
    if (!cut.link_backing_up(tch.entry, MoveKind::C, sec, std::nullopt, path.kerf_stack())) continue;
    if (tch.corner) {
      if (cut.link_backing_up(tch.exit, MoveKind::C, sec, std::nullopt, path.kerf_stack()))
        KERF_ASSERT(cut.at(tch.exit), "a corner touch leaves along the corner's second edge");
    } else if (geometry::distance(tch.entry.p, tch.exit.p) > 0) {
      path.step(tch.exit, 0.0, MoveKind::C, sec, 1);
    }
  }
  if (!next) return true;
  const int next_sec = cut.section_of(*next);
  if (!cut.link_backing_up(cut.pose_of(*next, dir), move_kind(cut.sample(*next).type), next_sec, std::nullopt,
                           path.kerf_stack()))
    return false;
  KERF_ASSERT(cut.at(cut.pose_of(*next, dir)), "a C section ends on the sample after it");
  cut.mark(next_sec, dir);
  return true;
}

}  // namespace kerf::planner
