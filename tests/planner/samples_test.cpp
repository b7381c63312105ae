// Every bundled sample: planned, verified by the independent checker, and compared with a
// golden summary (sections by type, lengths) in tests/data/golden/plan_summaries.json.
// KERF_UPDATE_GOLDEN=1 rewrites the golden file from the current planner.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "check/check.hpp"
#include "geometry/cgal/segment_tree.hpp"
#include "formats/readers.hpp"
#include "planner/section_planner.hpp"
#include "tests/support/tolerances.hpp"
#include "timing/timing.hpp"

using namespace kerf;
namespace fs = std::filesystem;

namespace {

const char* kGolden = "tests/data/golden/plan_summaries.json";

struct SampleCase {
  std::string file;
  std::vector<std::string> layers;
};

std::vector<SampleCase> samples() {
  std::vector<SampleCase> out;
  for (const auto& e : fs::directory_iterator("samples")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".toml") continue;
    SampleCase c{e.path().string(), {}};
    if (e.path().filename() == "sheet_inches.dxf") c.layers = {"CUT"};  // its NOTES layer is open
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const SampleCase& a, const SampleCase& b) { return a.file < b.file; });
  return out;
}

nlohmann::json summarize(const planner::Plan& plan) {
  const auto counts = planner::count_by_type(plan.sections).n;
  double unreachable = 0;
  for (const auto& u : plan.unreachable) unreachable += u.length;
  return {{"sections", {{"O", counts[0]}, {"C", counts[1]}, {"I", counts[2]}, {"S", counts[3]}}},
          {"cutting_mm", plan.cutting_length()},
          {"reversing_mm", plan.reversing_length()},
          {"link_mm", plan.link_length()},
          {"unreachable_mm", unreachable},
          {"complete", plan.status == planner::PlanStatus::Complete}};
}

}  // namespace

TEST(Samples, PlansPassCheckAndMatchGoldenSummaries) {
  nlohmann::json golden = nlohmann::json::object();
  if (std::ifstream in(kGolden); in) golden = nlohmann::json::parse(in);
  nlohmann::json now = nlohmann::json::object();
  const auto cases = samples();
  ASSERT_GE(cases.size(), 10u);
  for (const SampleCase& c : cases) {
    SCOPED_TRACE(c.file);
    formats::ReadOptions ro;
    ro.layers = c.layers;
    const formats::Drawing d = formats::read_drawing(c.file, ro);
    const planner::Plan plan = planner::SectionPlanner(planner::PlannerConfig{}).solve(d.outline);
    formats::TrajectoryMeta meta;
    meta.source = c.file;
    meta.kerf_version = "test";
    const formats::Trajectory traj = timing::time_plan(plan, {}, meta);
    std::vector<geometry::Polyline> unreachable;
    for (const auto& u : plan.unreachable) unreachable.push_back(u.points);
    const check::CheckReport r = check::check_trajectory(traj, d.outline, unreachable, {});
    EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations.front().message);
    const nlohmann::json s = summarize(plan);
    now[fs::path(c.file).filename().string()] = s;
    if (!golden.contains(fs::path(c.file).filename().string())) {
      ADD_FAILURE() << "no golden summary (run with KERF_UPDATE_GOLDEN=1)";
      continue;
    }
    const auto& g = golden[fs::path(c.file).filename().string()];
    EXPECT_EQ(s["sections"], g["sections"]);
    EXPECT_EQ(s["complete"], g["complete"]);
    for (const char* k : {"cutting_mm", "reversing_mm", "link_mm", "unreachable_mm"}) {
      const double want = g[k].get<double>(), got = s[k].get<double>();
      EXPECT_NEAR(got, want, test::kGoldenLengthRelative * std::max(want, 100.0)) << k;
    }
  }
  if (const char* u = std::getenv("KERF_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::ofstream(kGolden) << now.dump(2) << "\n";
  }
}

// The paper's cardioid (docs/design.md, Figures to beat: a = 300 mm, Rmin 127 mm), drawn as SVG and as DXF:
// the targets. The authors' plan travels 8.62 m and stops about 7 mm short of the
// cusp; ours must be complete, reach the cusp tip and travel at most 6.9 m.
class PaperCardioid : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperCardioid, CompleteReachesTheCuspAndBeatsTheTravelTarget) {
  constexpr double kTravelTargetMm = 6900.0;
  const geometry::Point tip{300.0, 0.0};  // t = 0 of x = a(2cos t - cos 2t), y = a(2sin t - sin 2t)
  const formats::Drawing d = formats::read_drawing(GetParam(), {});
  const planner::PlannerConfig cfg{};
  const planner::Plan plan = planner::SectionPlanner(cfg).solve(d.outline);
  EXPECT_EQ(plan.status, planner::PlanStatus::Complete);
  EXPECT_TRUE(plan.unreachable.empty());
  EXPECT_LE(plan.total_length(), kTravelTargetMm);
  double nearest = INFINITY;
  for (const auto& run : plan.path)
    for (size_t i = 1; i < run.points.size(); ++i) {
      const geometry::Point a = run.points[i - 1].pose.p, b = run.points[i].pose.p, ab = b - a;
      const double len2 = geometry::dot(ab, ab);
      const double u = len2 > 0 ? std::clamp(geometry::dot(tip - a, ab) / len2, 0.0, 1.0) : 0.0;
      nearest = std::min(nearest, geometry::distance(tip, a + u * ab));
    }
  EXPECT_LE(nearest, cfg.coverage_tol);
  formats::TrajectoryMeta meta;
  meta.source = GetParam();
  meta.kerf_version = "test";
  const check::CheckReport r = check::check_trajectory(timing::time_plan(plan, {}, meta), d.outline, {}, {});
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations.front().message);
}

INSTANTIATE_TEST_SUITE_P(Samples, PaperCardioid, ::testing::Values("samples/cardioid.svg", "samples/cardioid.dxf"),
                         [](const auto& param_info) { return fs::path(param_info.param).extension().string().substr(1); });

// The paper's square joined to a smaller inner square by a channel: the inner square's waste
// has no room for a 2*Rmin disc, so only pilot holes reach it. With --pilot-holes auto the
// plan is complete; every hole clears the part and the blade goes in within the hole.
TEST(Samples, SquareInSquareCompleteFromPilotHoles) {
  const formats::Drawing d = formats::read_drawing("samples/square_in_square.svg", {});
  planner::PlannerConfig cfg;
  ASSERT_EQ(planner::SectionPlanner(cfg).solve(d.outline).status, planner::PlanStatus::Incomplete);
  cfg.pilot_holes = planner::PilotHoles::Auto;
  const planner::Plan plan = planner::SectionPlanner(cfg).solve(d.outline);
  EXPECT_EQ(plan.status, planner::PlanStatus::Complete);
  ASSERT_FALSE(plan.pilot_holes.empty());
  std::vector<geometry::cgal::Segment> edges;
  for (const auto& loop : d.outline.loops)
    for (size_t i = 0; i < loop.points.size(); ++i)
      edges.push_back({loop.points[i], loop.points[(i + 1) % loop.points.size()]});
  const geometry::cgal::SegmentTree part_edges(std::move(edges));
  for (const auto& h : plan.pilot_holes) {
    EXPECT_TRUE(h.used);
    EXPECT_GE(part_edges.nearest(h.at).distance, cfg.pilot_hole_radius - test::kPilotHoleClearanceMm);
    EXPECT_LE(geometry::distance(h.at, h.blade), cfg.pilot_hole_radius + test::kPilotHoleClearanceMm);
  }
  formats::TrajectoryMeta meta;
  meta.source = "samples/square_in_square.svg";
  meta.kerf_version = "test";
  const check::CheckReport r = check::check_trajectory(timing::time_plan(plan, {}, meta), d.outline, {}, {});
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations.front().message);
}
