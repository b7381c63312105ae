// The summary `kerf plan` prints for each drawing (plan_summary.hpp).
#include "cli/plan_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace kerf::cli {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string metres(double mm) { return fixed(mm / 1000, 3) + " m"; }

// "traj.csv,gcode,plan.json": the chosen outputs, in their fixed order.
std::string written(const pipeline::Outputs& outputs) {
  std::string out;
  for (pipeline::Output o : pipeline::kAllOutputs)
    if (outputs.has(o)) {
      if (!out.empty()) out += ',';
      out += pipeline::extension(o);
    }
  return out;
}

void headline(std::ostream& m, const std::string& input, const std::string& stem, const pipeline::Result& r,
              const pipeline::Settings& s, const pipeline::Outputs& outputs) {
  const planner::Plan& plan = r.plan;
  const auto counts = planner::count_by_type(plan.sections).n;
  m << input << ": " << (plan.status == planner::PlanStatus::Complete ? "complete" : "INCOMPLETE") << ", "
    << plan.sections.size() << " sections (O " << counts[0] << ", C " << counts[1] << ", I " << counts[2]
    << ", S " << counts[3] << "), cut " << metres(plan.cutting_length()) << ", reversed "
    << metres(plan.reversing_length()) << ", links " << metres(plan.link_length()) << ", total "
    << metres(plan.total_length()) << ", " << fixed(r.source.duration, 1) << " s at " << fixed(s.timing.feed, 1)
    << " mm/s -> " << stem << ".{" << written(outputs) << "}";
}

// The first few stretches; every one, with its points and remedy, is in S.plan.json.
void unreachable(std::ostream& m, const std::string& stem, const planner::Plan& plan) {
  constexpr size_t kShown = 5;  // enough to locate the trouble, short enough to read
  if (plan.unreachable.empty()) return;
  double total_mm = 0;
  for (const auto& u : plan.unreachable) total_mm += u.length;
  m << "\n  " << plan.unreachable.size() << " unreachable stretch" << (plan.unreachable.size() == 1 ? "" : "es")
    << ", " << fixed(total_mm, 1) << " mm in all";
  for (size_t ui = 0; ui < std::min(kShown, plan.unreachable.size()); ++ui) {
    const auto& u = plan.unreachable[ui];
    m << "\n  unreachable: loop " << u.loop << " s " << fixed(u.s0, 1) << ".." << fixed(u.s1, 1) << " mm ("
      << fixed(u.length, 1) << " mm) near (" << fixed(u.points.front().x, 1) << ", " << fixed(u.points.front().y, 1)
      << "): " << u.reason;
    if (u.pilot_hole) m << "; pilot hole at (" << fixed(u.pilot_hole->x, 1) << ", " << fixed(u.pilot_hole->y, 1) << ")";
  }
  if (plan.unreachable.size() > kShown)
    m << "\n  ... and " << plan.unreachable.size() - kShown << " more in " << stem << ".plan.json";
}

void pilot_holes(std::ostream& m, const std::string& stem, const planner::Plan& plan) {
  const auto drilled = std::count_if(plan.pilot_holes.begin(), plan.pilot_holes.end(),
                                     [](const planner::PilotHole& h) { return h.used; });
  if (drilled > 0)
    m << "\n  " << drilled << " pilot hole" << (drilled == 1 ? "" : "s") << " drilled (radius "
      << fixed(plan.config.pilot_hole_radius, 1) << " mm), listed in " << stem << ".plan.json";
  if (plan.config.pilot_holes == planner::PilotHoles::Auto && !plan.unreachable.empty())
    m << "\n  warning: no pilot hole cuts what is left: it bends round the waste tighter than Rmin "
         "(a smaller Rmin or a drill can)";
}

// The planner's first warnings; a sheet of many small parts can give hundreds (one per loop
// with no room to turn), and every one is in S.plan.json.
void plan_warnings(std::ostream& m, const std::string& stem, const planner::Plan& plan) {
  constexpr size_t kShown = 10;  // a screenful beside the stretches above
  for (size_t i = 0; i < std::min(kShown, plan.warnings.size()); ++i) m << "\n  warning: " << plan.warnings[i];
  if (plan.warnings.size() > kShown)
    m << "\n  ... and " << plan.warnings.size() - kShown << " more warnings in " << stem << ".plan.json";
}

}  // namespace

std::string plan_summary(const std::string& input, const std::string& stem, const pipeline::Result& result,
                         const pipeline::Settings& settings, const pipeline::Outputs& outputs) {
  std::ostringstream m;
  headline(m, input, stem, result, settings, outputs);
  unreachable(m, stem, result.plan);
  pilot_holes(m, stem, result.plan);
  for (const auto& w : result.drawing.warnings) m << "\n  warning: " << w;
  plan_warnings(m, stem, result.plan);
  return m.str();
}

}  // namespace kerf::cli
