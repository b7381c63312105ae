#include "planner/section_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/invariant.hpp"
#include "geometry/offset.hpp"
#include "geometry/validate.hpp"
#include "geometry/ring.hpp"
#include "planner/closure.hpp"
#include "planner/coverage.hpp"
#include "planner/loop_planner.hpp"
#include "planner/pilot_cover.hpp"
#include "planner/tuning.hpp"
#include "planner/unreachable.hpp"
#include "planner/validate.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;
using geometry::Pose;
constexpr double kPi = std::numbers::pi;

struct LoopState {
  Curve curve;
  LoopSections sections;
  LoopInput input;
};

// A hole starts from a pilot hole at the centre of the reorientation disc of its start
// sample; the blade goes in there with whichever heading gives the shortest way to the start.
bool enter_hole(const LoopSections& secs, int loop, const Pose& start, const ConnectContext& ctx, PathBuilder& path,
                Plan& plan) {
  const auto& smp = secs.samples;
  auto it = std::find_if(smp.begin(), smp.end(),
                         [&](const Sample& s) { return s.on_closure && geometry::distance(s.p, start.p) < 1e-9; });
  const Point pilot = it != smp.end() ? it->disc_centre : start.p;
  std::optional<Connection> best_c;
  double best_h = 0;
  for (int k = 0; k < tuning::kPilotHeadings; ++k) {
    const double th = 2.0 * kPi * k / tuning::kPilotHeadings;
    const Connection c = connect({pilot, th}, start, ctx, ConnectLevel::Single);
    if (c.ok && (!best_c || c.length < best_c->length)) {
      best_c = c;
      best_h = th;
    }
  }
  for (int k = 0; k < tuning::kPilotHeadingsFull && !best_c; ++k) {
    const double th = 2.0 * kPi * k / tuning::kPilotHeadingsFull;
    const Connection c = connect({pilot, th}, start, ctx, ConnectLevel::Full);
    if (c.ok) {
      best_c = c;
      best_h = th;
    }
  }
  if (!best_c) return false;
  path.begin_cut({pilot, best_h});
  for (const DubinsPath& leg : best_c->legs) path.dubins(leg, MoveKind::Link, -1);
  plan.pilot_holes.push_back({loop, pilot, true, pilot});
  plan.links.push_back({static_cast<int>(plan.links.size()), LinkKind::Pilot, -1, -1, best_c->length});
  return true;
}

// From the end of an outer boundary through waste to the next loop's start.
bool travel_to(const Pose& start, const ConnectContext& ctx, PathBuilder& path, Plan& plan) {
  const Connection c = connect(path.pose(), start, ctx);
  if (!c.ok) return false;
  for (const DubinsPath& leg : c.legs) path.dubins(leg, MoveKind::Link, -1);
  plan.links.push_back({static_cast<int>(plan.links.size()), LinkKind::Travel, -1, -1, c.length});
  return true;
}

}  // namespace

SectionPlanner::SectionPlanner(PlannerConfig config) : config_(config) {
  if (!(config_.rmin > 0) || !std::isfinite(config_.rmin))
    throw std::invalid_argument("Rmin must be a positive number of mm");
  if (!(config_.kerf >= 0) || !std::isfinite(config_.kerf))
    throw std::invalid_argument("kerf width must be zero or a positive number of mm");
}

Plan SectionPlanner::solve(const geometry::Outline& drawing) const {
  Plan plan;
  plan.config = config_;
  plan.target = config_.kerf > 0 ? geometry::offset_into_waste(drawing, 0.5 * config_.kerf) : drawing;
  const geometry::Outline& target = plan.target;
  if constexpr (kInvariantsOn) {
    geometry::validate_outline(drawing);
    geometry::validate_outline(target);
  }
  const WasteMap waste(target, config_.waste_tol);

  // Sections of every loop.
  std::vector<LoopState> loops;
  loops.reserve(target.loops.size());
  for (size_t li = 0; li < target.loops.size(); ++li) {
    const geometry::Loop& loop = target.loops[li];
    // Rounding a reflex vertex stays in waste: only coverage bounds it.
    Curve curve(loop.points, config_.waste_tol, 0.5 * config_.coverage_tol, config_.corner_angle);
    LoopSections secs = make_sections(curve, waste, config_, loop.is_hole());
    loops.push_back({std::move(curve), std::move(secs), {}});
  }
  for (size_t li = 0; li < loops.size(); ++li) {
    LoopState& st = loops[li];
    st.input.loop_id = static_cast<int>(li);
    st.input.curve = &st.curve;
    st.input.sections = &st.sections;
    st.input.sample_section.assign(st.sections.samples.size(), -1);
    for (const auto& run : st.sections.runs) {
      Section s;
      s.id = static_cast<int>(plan.sections.size());
      s.loop = static_cast<int>(li);
      s.type = run.type;
      const auto& smp = st.sections.samples;
      s.s0 = smp[run.first].s;
      const size_t after = (run.last + 1) % smp.size();
      s.s1 = after == run.first ? s.s0 : smp[after].s;
      s.length = std::fmod(s.s1 - s.s0 + 2 * st.curve.length(), st.curve.length());
      if (s.length == 0 && st.sections.runs.size() == 1) s.length = st.curve.length();
      for (size_t k = run.first;; k = (k + 1) % smp.size()) {
        st.input.sample_section[k] = s.id;
        if (k == run.last) break;
      }
      plan.sections.push_back(s);
    }
  }

  for (const LoopState& st : loops) {
    geometry::Polyline b = closure_boundary(st.sections, waste, 2.0 * config_.rmin);
    if (!b.empty()) plan.closure.push_back(std::move(b));
  }

  // Disc centres in open waste: via points for the link search.
  LegMemo legs;
  ConnectContext ctx;
  ctx.waste = &waste;
  ctx.legs = &legs;
  ctx.rmin = config_.rmin;
  for (const LoopState& st : loops) {
    const auto& smp = st.sections.samples;
    const size_t every = std::max<size_t>(1, smp.size() / tuning::kViaPointsPerLoop);
    for (size_t k = 0; k < smp.size(); k += every)
      if (smp[k].on_closure) ctx.via_points.push_back(smp[k].disc_centre);
  }

  LoopPlanner solver(config_, waste, ctx);
  PathBuilder path;
  int next_order = 0;
  LoopBookkeeping book{&plan.sections, &plan.links, &next_order};

  // Parts in greedy nearest order; holes first, each from a pilot hole inside it.
  std::vector<bool> part_done(target.parts.size(), false);
  bool blade_outside = false;  // the blade ended an outer boundary and may travel in waste
  for (size_t count = 0; count < target.parts.size(); ++count) {
    size_t best = target.parts.size();
    double best_d = INFINITY;
    for (size_t p = 0; p < target.parts.size(); ++p) {
      if (part_done[p]) continue;
      const auto& ring = target.loops[target.parts[p].outer].points;
      const double d = path.empty() ? static_cast<double>(p) : geometry::distance(path.pose().p, ring.front());
      if (d < best_d) { best_d = d; best = p; }
    }
    part_done[best] = true;
    const geometry::Part& part = target.parts[best];
    std::vector<int> order = part.holes;
    order.push_back(part.outer);
    for (int li : order) {
      LoopState& st = loops[li];
      const bool hole = target.loops[li].is_hole();
      auto reach = [&](const Pose& start) {
        if (hole) return enter_hole(st.sections, static_cast<int>(li), start, ctx, path, plan);
        if (blade_outside && !path.empty() && travel_to(start, ctx, path, plan)) return true;
        path.begin_cut(start);
        return true;
      };
      const LoopOutcome outcome = solver.plan(st.input, path, book, reach);
      blade_outside = !hole && outcome == LoopOutcome::Planned;
      if (outcome == LoopOutcome::NoEntry)
        plan.warnings.push_back("loop " + std::to_string(li) + (hole ? " (hole)" : "") +
                                (config_.pilot_holes == PilotHoles::Auto ? ": no room for a 2*Rmin disc; left to pilot holes"
                                                                         : ": no room for a 2*Rmin disc; not cut"));
    }
  }

  if (config_.pilot_holes == PilotHoles::Auto) {
    std::vector<const LoopInput*> pilot_loops;
    for (const LoopState& st : loops) pilot_loops.push_back(&st.input);
    for (const PilotHole& h : cut_from_pilot_holes(config_, waste, pilot_loops, path)) plan.pilot_holes.push_back(h);
  }
  path.end_cut();
  plan.path = path.runs();
  // Sections first cut from a pilot hole take their place in the order now.
  for (const PathRun& r : plan.path)
    if (r.section >= 0 && plan.sections[static_cast<size_t>(r.section)].order < 0) {
      Section& s = plan.sections[static_cast<size_t>(r.section)];
      s.order = next_order++;
      s.direction = s.type == SectionType::S ? 0 : r.direction;
    }
  std::vector<LoopToReport> to_report;
  for (const LoopState& st : loops) to_report.push_back({&st.curve, &st.sections});
  report_uncovered(plan, to_report, waste);
  plan.status = plan.unreachable.empty() ? PlanStatus::Complete : PlanStatus::Incomplete;
  if constexpr (kInvariantsOn) validate_plan(plan);
  return plan;
}

}  // namespace kerf::planner
