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
#include "pipeline/pipeline.hpp"
#include "planner/section_planner.hpp"
#include "tests/support/tolerances.hpp"
#include "path_distance.hpp"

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

// The plan kerf plan makes of `file` (src/pipeline: read, plan, time), nothing rendered.
pipeline::Result planned(const std::string& file, const pipeline::Settings& settings = {}) {
  return pipeline::run(file, settings, {});
}

// The independent checker's verdict on it; `excluded` leaves the plan's unreachable stretches
// out of coverage, as kerf check does with the plan.json beside the trajectory.
check::CheckReport checked(const pipeline::Result& r, bool excluded) {
  std::vector<geometry::Polyline> unreachable;
  if (excluded)
    for (const auto& u : r.plan.unreachable) unreachable.push_back(u.points);
  return check::check_trajectory(r.trajectory, r.drawing.outline, unreachable, {});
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
    pipeline::Settings settings;
    settings.read.layers = c.layers;
    const pipeline::Result result = planned(c.file, settings);
    const planner::Plan& plan = result.plan;
    const check::CheckReport r = checked(result, true);
    EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations.front().message);
    const nlohmann::json s = summarize(plan);
    now[fs::path(c.file).filename().string()] = s;
    if (!golden.contains(fs::path(c.file).filename().string())) {
      ADD_FAILURE() << "no golden summary (run with KERF_UPDATE_GOLDEN=1)";
      continue;
    }
    const auto& g = golden[fs::path(c.file).filename().string()];
    // The same sections; the plan no longer in travel and no less complete than the golden
    // one (it may get shorter: then the golden file is rewritten with KERF_UPDATE_GOLDEN=1).
    EXPECT_EQ(s["sections"], g["sections"]);
    if (g["complete"].get<bool>()) {
      EXPECT_TRUE(s["complete"].get<bool>());
    }
    auto total = [](const nlohmann::json& j) {
      return j["cutting_mm"].get<double>() + j["reversing_mm"].get<double>() + j["link_mm"].get<double>();
    };
    EXPECT_LE(total(s), total(g) * (1.0 + test::kGoldenNoLongerRelative)) << "travel";
    EXPECT_LE(s["unreachable_mm"].get<double>(),
              g["unreachable_mm"].get<double>() * (1.0 + test::kGoldenNoLongerRelative) + 1e-6) << "unreachable_mm";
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
  const planner::PlannerConfig cfg{};
  const pipeline::Result result = planned(GetParam());
  const planner::Plan& plan = result.plan;
  EXPECT_EQ(plan.status, planner::PlanStatus::Complete);
  EXPECT_TRUE(plan.unreachable.empty());
  EXPECT_LE(plan.total_length(), kTravelTargetMm);
  const double nearest = test::distance_to_path(plan, tip);
  EXPECT_LE(nearest, cfg.coverage_tol);
  const check::CheckReport r = checked(result, false);
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations.front().message);
}

INSTANTIATE_TEST_SUITE_P(Samples, PaperCardioid, ::testing::Values("samples/cardioid.svg", "samples/cardioid.dxf"),
                         [](const auto& param_info) { return fs::path(param_info.param).extension().string().substr(1); });

// The paper's square joined to a smaller inner square by a channel: the inner square's waste
// has no room for a 2*Rmin disc, so only pilot holes reach it. With --pilot-holes auto the
// plan is complete; every hole clears the part and the blade goes in within the hole.
TEST(Samples, SquareInSquareCompleteFromPilotHoles) {
  pipeline::Settings settings;
  ASSERT_EQ(planned("samples/square_in_square.svg", settings).plan.status, planner::PlanStatus::Incomplete);
  settings.planner.pilot_holes = planner::PilotHoles::Auto;
  const pipeline::Result result = planned("samples/square_in_square.svg", settings);
  const planner::Plan& plan = result.plan;
  const planner::PlannerConfig& cfg = settings.planner;
  const formats::Drawing& d = result.drawing;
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
  const check::CheckReport r = checked(result, false);
  EXPECT_TRUE(r.ok()) << (r.violations.empty() ? "" : r.violations.front().message);
}
