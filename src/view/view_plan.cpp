// plan.json (docs/formats.md) as the viewer holds it, read by exporters/plan_json_read.hpp.
#include "view/view_plan.hpp"

#include "exporters/loop_arc.hpp"

namespace kerf::view {
namespace {

ViewPlan view_plan_of(exporters::PlanFile f) {
  ViewPlan p;
  if (!f.has_geometry) {
    f.loops.clear();  // part and hole alone draw nothing
    p.warnings.push_back("plan.json has no loop geometry: the target curve is not drawn");
  }
  for (const auto& s : f.sections) {
    ViewSection v{s, 0.0, {}};
    if (!f.loops.empty()) v.points = loop_stretch(f.loops[static_cast<size_t>(s.loop)].points, s.s0, s.s1, s.length);
    p.sections.push_back(std::move(v));
  }
  for (const auto& l : f.links) p.links.push_back({l, {}, -1.0, -1.0});
  p.file = std::move(f);
  return p;
}

}  // namespace

ViewPlan parse_view_plan(const std::string& json_text, const std::string& where) {
  return view_plan_of(exporters::parse_plan_file(json_text, where));
}

ViewPlan read_view_plan(const std::string& path) { return view_plan_of(exporters::read_plan_file(path)); }

Polyline loop_stretch(const Polyline& loop, double s0, double s1, double length) {
  return exporters::loop_arc::stretch(loop, s0, s1, length);
}

}  // namespace kerf::view
