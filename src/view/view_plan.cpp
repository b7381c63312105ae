// plan.json (docs/formats.md) into the viewer's value types, read by exporters/plan_json_read.hpp.
#include "view/view_plan.hpp"

#include "exporters/loop_arc.hpp"
#include "exporters/plan_json_read.hpp"

namespace kerf::view {
namespace {

Xy xy(exporters::PlanXy p) { return {p.x, p.y}; }

Polyline polyline(const exporters::PlanXyLine& line) {
  Polyline out;
  out.reserve(line.size());
  for (const auto& p : line) out.push_back(xy(p));
  return out;
}

void copy_summary(const exporters::PlanFile& f, ViewPlan& p) {
  p.source_file = f.source_file;
  p.units = f.units;
  p.tool = f.tool;
  p.kerf_version = f.kerf_version;
  p.rmin = f.rmin;
  p.feed = f.feed;
  p.kerf = f.kerf;
  p.cutting = f.cutting;
  p.reversing = f.reversing;
  p.link = f.link;
  p.total = f.total.value_or(f.cutting + f.reversing + f.link);
  p.duration = f.duration;
  p.warnings = f.warnings;
  p.complete = f.unreachable.empty();
}

void copy_loops_and_sections(const exporters::PlanFile& f, ViewPlan& p) {
  if (f.has_geometry) {
    for (const auto& l : f.loops) p.loops.push_back({polyline(l.points), l.part, l.hole});
    for (const auto& c : f.closure) p.closure.push_back(polyline(c));
  } else {
    p.warnings.push_back("plan.json has no loop geometry: the target curve is not drawn");
  }
  for (const auto& s : f.sections) {
    ViewSection v;
    v.id = s.id;
    v.loop = s.loop;
    v.type = static_cast<PathKind>(s.type);  // the enum's values are plan.json's letters
    v.s0 = s.s0;
    v.s1 = s.s1;
    v.length = s.length;
    v.order = s.order;
    v.direction = s.direction;
    if (!p.loops.empty()) v.points = loop_stretch(p.loops[static_cast<size_t>(s.loop)].points, s.s0, s.s1, s.length);
    p.sections.push_back(std::move(v));
  }
}

void copy_remarks(const exporters::PlanFile& f, ViewPlan& p) {
  for (const auto& l : f.links) p.links.push_back({l.id, l.kind, l.from_section, l.to_section, l.length, {}, -1.0, -1.0});
  for (const auto& u : f.unreachable) {
    ViewUnreachable v{u.loop, u.s0, u.s1, u.length, polyline(u.points), std::nullopt, polyline(u.relief_cut), u.reason};
    if (u.pilot_hole) v.pilot_hole = xy(*u.pilot_hole);
    p.unreachable.push_back(std::move(v));
  }
  for (const auto& h : f.pilot_holes) {
    ViewPilotHole v{h.loop, xy(h.at), std::nullopt};
    if (h.blade) v.blade = xy(*h.blade);
    p.pilot_holes.push_back(v);
  }
}

ViewPlan view_plan_of(const exporters::PlanFile& f) {
  ViewPlan p;
  copy_summary(f, p);
  copy_loops_and_sections(f, p);
  copy_remarks(f, p);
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
