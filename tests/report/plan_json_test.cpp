// S.plan.json is written a member at a time (exporters/plan_json.cpp); its text must stay
// nlohmann-json's dump(2) of the whole plan as one tree, byte for byte. The tree is built
// here as the writer built it before, for every sample at two blades.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "exporters/plan_json.hpp"
#include "geometry/ring.hpp"
#include "tests/timing/sample_plans.hpp"

namespace kerf::test {
namespace {

using nlohmann::json;

json points_tree(const geometry::Polyline& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back({p.x, p.y});
  return a;
}

json unreachable_tree(const planner::Unreachable& u) {
  json remedy = json::object();
  if (u.pilot_hole) remedy["pilot_hole"] = {u.pilot_hole->x, u.pilot_hole->y};
  if (!u.relief_cut.empty()) remedy["relief_cut"] = points_tree(u.relief_cut);
  return {{"loop", u.loop}, {"s0", u.s0}, {"s1", u.s1}, {"length", u.length},
          {"points", points_tree(u.points)}, {"remedy", remedy}, {"reason", u.reason}};
}

// The plan as one nlohmann tree, dumped: what S.plan.json has always been.
std::string tree_dump(const planner::Plan& plan, const exporters::PlanSource& src) {
  json j;
  j["format"] = "kerf-plan";
  j["version"] = 1;
  j["kerf_version"] = KERF_VERSION;
  j["source"] = {{"file", src.file}, {"sha256", src.sha256}, {"units", src.units}};
  const auto& c = plan.config;
  j["parameters"] = {{"rmin", c.rmin}, {"feed", src.feed}, {"kerf", c.kerf}, {"kerf_offset", 0.5 * c.kerf},
                     {"tool", src.tool}, {"chord_tol", src.chord_tol},
                     {"pilot_holes", c.pilot_holes == planner::PilotHoles::Auto ? "auto" : "report"},
                     {"pilot_hole_radius", c.pilot_hole_radius}, {"coverage_tol", c.coverage_tol},
                     {"tooth_pitch", c.tooth_pitch}};
  j["loops"] = json::array();
  j["geometry"]["loops"] = json::array();
  for (size_t i = 0; i < plan.target.loops.size(); ++i) {
    const auto& l = plan.target.loops[i];
    j["loops"].push_back({{"id", i}, {"part", l.part}, {"hole", l.is_hole()},
                          {"length", geometry::perimeter(l.points)},
                          {"area", std::abs(geometry::signed_area(l.points))}});
    j["geometry"]["loops"].push_back(points_tree(l.points));
  }
  j["geometry"]["closure"] = json::array();
  for (const auto& ring : plan.closure) j["geometry"]["closure"].push_back(points_tree(ring));
  j["parts"] = json::array();
  for (size_t i = 0; i < plan.target.parts.size(); ++i)
    j["parts"].push_back({{"id", i}, {"outer", plan.target.parts[i].outer}, {"holes", plan.target.parts[i].holes}});
  j["sections"] = json::array();
  for (const auto& s : plan.sections)
    j["sections"].push_back({{"id", s.id}, {"loop", s.loop}, {"type", std::string(1, planner::to_char(s.type))},
                             {"s0", s.s0}, {"s1", s.s1}, {"length", s.length}, {"order", s.order},
                             {"direction", s.direction}});
  j["links"] = json::array();
  for (const auto& l : plan.links)
    j["links"].push_back({{"id", l.id}, {"kind", planner::to_string(l.kind)}, {"from_section", l.from_section},
                          {"to_section", l.to_section}, {"length", l.length}});
  j["unreachable"] = json::array();
  for (const auto& u : plan.unreachable) j["unreachable"].push_back(unreachable_tree(u));
  j["pilot_holes"] = json::array();
  for (const auto& p : plan.pilot_holes)
    j["pilot_holes"].push_back({{"loop", p.loop}, {"at", {p.at.x, p.at.y}}, {"used", p.used},
                                {"blade", {p.blade.x, p.blade.y}}});
  j["lengths"] = {{"cutting", plan.cutting_length()}, {"reversing", plan.reversing_length()},
                  {"link", plan.link_length()}, {"total", plan.total_length()}};
  j["duration"] = src.duration;
  j["complete"] = plan.unreachable.empty();
  j["warnings"] = plan.warnings;
  return j.dump(2) + "\n";
}

TEST(PlanJson, StreamedTextIsTheTreeDumped) {
  // What the samples must exercise between them, so that no member goes untested.
  size_t unreachable = 0, relief = 0, pilots = 0, warnings = 0, holes = 0;
  for (const std::string& name : sample_drawings())
    for (double rmin : {0.0, 40.0}) {
      SCOPED_TRACE(name + " at rmin " + std::to_string(rmin));
      const SamplePlan& sp = sample_plan(name, rmin);
      exporters::PlanSource src;
      src.file = "samples/" + name;
      src.sha256 = "0123abcd";
      src.units = "mm \"quoted\"\n";  // escapes survive the re-indenting
      src.tool = "paper-create";
      src.feed = sp.cfg.feed;
      src.duration = timing::duration(sp.traj);
      const std::string streamed = exporters::plan_json(sp.plan, src);
      ASSERT_EQ(streamed, tree_dump(sp.plan, src));
      unreachable += sp.plan.unreachable.size();
      for (const auto& u : sp.plan.unreachable) relief += u.relief_cut.empty() ? 0 : 1;
      pilots += sp.plan.pilot_holes.size();
      warnings += sp.plan.warnings.size();
      for (const auto& p : sp.plan.target.parts) holes += p.holes.size();
    }
  EXPECT_GT(unreachable, 0u);
  EXPECT_GT(relief, 0u);
  EXPECT_GT(pilots, 0u);
  EXPECT_GT(warnings, 0u);
  EXPECT_GT(holes, 0u);
  // An empty plan writes empty arrays as "[]".
  planner::Plan empty;
  empty.config.rmin = 127.0;
  EXPECT_EQ(exporters::plan_json(empty, {}), tree_dump(empty, {}));
}

}  // namespace
}  // namespace kerf::test
