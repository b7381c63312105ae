#include "exporters/plan_json.hpp"

#include <nlohmann/json.hpp>

#include "geometry/ring.hpp"

namespace kerf::exporters {

using nlohmann::json;

std::string plan_json(const planner::Plan& plan, const PlanSource& src) {
  json j;
  j["format"] = "kerf-plan";
  j["version"] = 1;
  j["kerf_version"] = KERF_VERSION;
  j["source"] = {{"file", src.file}, {"sha256", src.sha256}, {"units", src.units}};
  const auto& cfg = plan.config;
  j["parameters"] = {{"rmin", cfg.rmin},
                     {"feed", src.feed},
                     {"kerf", cfg.kerf},
                     {"kerf_offset", 0.5 * cfg.kerf},
                     {"tool", src.tool},
                     {"chord_tol", src.chord_tol},
                     {"pilot_holes", cfg.pilot_holes == planner::PilotHoles::Auto ? "auto" : "report"},
                     {"pilot_hole_radius", cfg.pilot_hole_radius},
                     {"coverage_tol", cfg.coverage_tol},
                     {"tooth_pitch", cfg.tooth_pitch}};
  json loops = json::array();
  for (size_t i = 0; i < plan.target.loops.size(); ++i) {
    const auto& l = plan.target.loops[i];
    loops.push_back({{"id", i},
                     {"part", l.part},
                     {"hole", l.is_hole()},
                     {"length", geometry::perimeter(l.points)},
                     {"area", std::abs(geometry::signed_area(l.points))}});
  }
  j["loops"] = loops;
  json parts = json::array();
  for (size_t i = 0; i < plan.target.parts.size(); ++i)
    parts.push_back({{"id", i}, {"outer", plan.target.parts[i].outer}, {"holes", plan.target.parts[i].holes}});
  j["parts"] = parts;
  json sections = json::array();
  for (const auto& s : plan.sections)
    sections.push_back({{"id", s.id},
                        {"loop", s.loop},
                        {"type", std::string(1, planner::to_char(s.type))},
                        {"s0", s.s0},
                        {"s1", s.s1},
                        {"length", s.length},
                        {"order", s.order},
                        {"direction", s.direction}});
  j["sections"] = sections;
  json links = json::array();
  for (const auto& l : plan.links)
    links.push_back({{"id", l.id}, {"kind", planner::to_string(l.kind)}, {"from_section", l.from_section},
                     {"to_section", l.to_section}, {"length", l.length}});
  j["links"] = links;
  json unreachable = json::array();
  for (const auto& u : plan.unreachable) {
    json pts = json::array();
    for (const auto& p : u.points) pts.push_back({p.x, p.y});
    json remedy = json::object();
    if (u.pilot_hole) remedy["pilot_hole"] = {u.pilot_hole->x, u.pilot_hole->y};
    if (!u.relief_cut.empty()) {
      json rc = json::array();
      for (const auto& p : u.relief_cut) rc.push_back({p.x, p.y});
      remedy["relief_cut"] = rc;
    }
    unreachable.push_back({{"loop", u.loop}, {"s0", u.s0}, {"s1", u.s1}, {"length", u.length},
                           {"points", pts}, {"remedy", remedy}, {"reason", u.reason}});
  }
  j["unreachable"] = unreachable;
  json pilots = json::array();
  for (const auto& p : plan.pilot_holes) pilots.push_back({{"loop", p.loop}, {"at", {p.at.x, p.at.y}}, {"used", p.used}, {"blade", {p.blade.x, p.blade.y}}});
  j["pilot_holes"] = pilots;
  j["lengths"] = {{"cutting", plan.cutting_length()},
                  {"reversing", plan.reversing_length()},
                  {"link", plan.link_length()},
                  {"total", plan.total_length()}};
  j["duration"] = src.duration;
  j["complete"] = plan.unreachable.empty();
  j["warnings"] = plan.warnings;
  // Geometry, so reports can be drawn again without planning: the followed curve (after the
  // kerf offset) and the closure's boundary, as closed polylines in mm.
  auto ring_json = [](const geometry::Polyline& ring) {
    json r = json::array();
    for (const auto& p : ring) r.push_back({p.x, p.y});
    return r;
  };
  json geo_loops = json::array();
  for (const auto& l : plan.target.loops) geo_loops.push_back(ring_json(l.points));
  json geo_closure = json::array();
  for (const auto& c : plan.closure) geo_closure.push_back(ring_json(c));
  j["geometry"] = {{"loops", geo_loops}, {"closure", geo_closure}};
  return j.dump(2) + "\n";
}

}  // namespace kerf::exporters
