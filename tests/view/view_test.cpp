// kerf_view without a browser: decimation, plan.json reading, section stretches, link
// geometry, stops, run logs (cross-track, progress, worst spots) and the page's data block.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formats/input_error.hpp"
#include "view/decimate.hpp"
#include "view/run_log.hpp"
#include "view/view.hpp"
#include "view/view_plan.hpp"

namespace kv = kerf::view;
using kerf::formats::TrajectoryRow;

namespace {

// Linear interpolation in time of kept rows at an original row's time.
struct Lerp {
  double x, y;
};
Lerp interpolate(const std::vector<TrajectoryRow>& rows, const std::vector<size_t>& kept, double t) {
  size_t k = 0;
  while (k + 1 < kept.size() && rows[kept[k + 1]].t <= t) ++k;
  if (k + 1 >= kept.size()) return {rows[kept[k]].x, rows[kept[k]].y};
  const TrajectoryRow &a = rows[kept[k]], &b = rows[kept[k + 1]];
  const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
}

TrajectoryRow row(double t, double x, double y, double theta, double v, int dir, int section, char kind) {
  TrajectoryRow r;
  r.t = t, r.x = x, r.y = y, r.theta = theta, r.v = v, r.dir = dir, r.section = section, r.kind = kind;
  return r;
}

// A circle of radius 100 mm at 10 mm/s, with a speed ramp, a stop and a link at the end.
std::vector<TrajectoryRow> circle_rows() {
  std::vector<TrajectoryRow> rows;
  const double dt = 0.05, radius = 100.0;
  double s = 0.0, t = 0.0;
  for (int i = 0; i <= 2000; ++i, t += dt) {
    const double v = std::min(10.0, 1.0 + 0.5 * t);  // accelerates, then cruises
    const int section = i < 1000 ? 0 : 1;
    const char kind = i < 1500 ? 'O' : 'L';
    const int dir = (i >= 700 && i < 720) ? 0 : 1;
    rows.push_back(row(t, radius * std::cos(s / radius), radius * std::sin(s / radius), s / radius + M_PI / 2,
                       dir ? v : 0.0, dir, kind == 'L' ? -1 : section, kind));
    if (dir) s += v * dt;
  }
  return rows;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / ("kerf-view-test-" + name)).string();
  std::ofstream(path) << text;
  return path;
}

std::string square_plan_json(const std::string& extra_warning = "") {
  nlohmann::json j = {
      {"format", "kerf-plan"}, {"version", 1}, {"kerf_version", "0.1.0"},
      {"source", {{"file", "square.svg"}, {"units", "mm"}}},
      {"parameters", {{"rmin", 127.0}, {"feed", 26.6}, {"kerf", 0.0}, {"tool", "t"}}},
      {"loops", {{{"id", 0}, {"part", 0}, {"hole", false}, {"length", 400.0}}}},
      {"parts", {{{"id", 0}, {"outer", 0}, {"holes", nlohmann::json::array()}}}},
      {"sections", {{{"id", 0}, {"loop", 0}, {"type", "O"}, {"s0", 50.0}, {"s1", 150.0}, {"length", 100.0}, {"order", 0}, {"direction", 1}},
                    {{"id", 1}, {"loop", 0}, {"type", "C"}, {"s0", 350.0}, {"s1", 50.0}, {"length", 100.0}, {"order", 1}, {"direction", 1}}}},
      {"links", {{{"id", 0}, {"kind", "dubins"}, {"from_section", 0}, {"to_section", 1}, {"length", 30.0}},
                 {{"id", 1}, {"kind", "dubins"}, {"from_section", 1}, {"to_section", 0}, {"length", 10.0}},
                 {{"id", 2}, {"kind", "search"}, {"from_section", 0}, {"to_section", 1}, {"length", 50.0}}}},
      {"unreachable", nlohmann::json::array()},
      {"pilot_holes", nlohmann::json::array()},
      {"lengths", {{"cutting", 200.0}, {"reversing", 0.0}, {"link", 90.0}, {"total", 290.0}}},
      {"duration", 20.0}, {"complete", true},
      {"warnings", extra_warning.empty() ? nlohmann::json::array() : nlohmann::json::array({extra_warning})},
      {"geometry", {{"loops", {{{0, 0}, {100, 0}, {100, 100}, {0, 100}}}}, {"closure", nlohmann::json::array()}}}};
  return j.dump();
}

// Straight link rows along x from x0, `n` rows 1 mm apart.
void add_link_run(std::vector<TrajectoryRow>& rows, double& t, double x0, int n) {
  for (int i = 0; i < n; ++i, t += 0.1) rows.push_back(row(t, x0 + i, -20.0, 0.0, 10.0, 1, -1, 'L'));
}

}  // namespace

TEST(ViewDecimate, StraightLineAtOneSpeedKeepsOnlyItsEnds) {
  std::vector<double> t, x;
  for (int i = 0; i <= 100; ++i) t.push_back(0.1 * i), x.push_back(2.0 * i);
  const std::vector<size_t> kept = kv::decimate(t, {{&x, 0.01}}, std::vector<bool>(t.size(), false));
  EXPECT_EQ(kept, (std::vector<size_t>{0, 100}));
}

TEST(ViewDecimate, ForcedRowsAreKeptAndEveryDroppedRowIsWithinTolerance) {
  std::vector<double> t, x;
  std::vector<bool> forced(500, false);
  for (int i = 0; i < 500; ++i) t.push_back(0.05 * i), x.push_back(30.0 * std::sin(0.02 * i));
  forced[123] = forced[321] = true;
  const double tol = 0.05;
  const std::vector<size_t> kept = kv::decimate(t, {{&x, tol}}, forced);
  EXPECT_LT(kept.size(), t.size() / 3);
  EXPECT_TRUE(std::find(kept.begin(), kept.end(), 123) != kept.end());
  EXPECT_TRUE(std::find(kept.begin(), kept.end(), 321) != kept.end());
  for (size_t k = 0; k + 1 < kept.size(); ++k)
    for (size_t i = kept[k] + 1; i < kept[k + 1]; ++i) {
      const double u = (t[i] - t[kept[k]]) / (t[kept[k + 1]] - t[kept[k]]);
      EXPECT_LE(std::abs(x[i] - (x[kept[k]] + u * (x[kept[k + 1]] - x[kept[k]]))), tol) << "row " << i;
    }
}

TEST(ViewDecimate, TrajectoryKeepsEveryChangeAndFollowsThePathInTime) {
  const std::vector<TrajectoryRow> rows = circle_rows();
  const kv::DecimateSettings settings;
  const std::vector<size_t> kept = kv::decimate_trajectory(rows, settings);
  EXPECT_LT(kept.size(), rows.size() / 2);
  for (size_t i = 1; i < rows.size(); ++i)
    if (rows[i].kind != rows[i - 1].kind || rows[i].dir != rows[i - 1].dir || rows[i].section != rows[i - 1].section) {
      EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), i)) << "change at row " << i;
      EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), i - 1)) << "before the change at row " << i;
    }
  double worst = 0.0;
  for (const TrajectoryRow& r : rows) {
    const Lerp p = interpolate(rows, kept, r.t);
    worst = std::max(worst, std::hypot(p.x - r.x, p.y - r.y));
  }
  EXPECT_LE(worst, settings.position_mm + 1e-9);
}

TEST(ViewPlan, LoopStretchFollowsTheLoopAndWraps) {
  const kv::Polyline square{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const kv::Polyline a = kv::loop_stretch(square, 50, 150, 100);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_NEAR(a[0].x, 50, 1e-9);
  EXPECT_NEAR(a[1].x, 100, 1e-9);
  EXPECT_NEAR(a[1].y, 0, 1e-9);
  EXPECT_NEAR(a[2].y, 50, 1e-9);
  const kv::Polyline wrap = kv::loop_stretch(square, 350, 50, 100);  // past the first vertex
  ASSERT_GE(wrap.size(), 3u);
  EXPECT_NEAR(wrap.front().x, 0, 1e-9);
  EXPECT_NEAR(wrap.front().y, 50, 1e-9);
  EXPECT_NEAR(wrap.back().x, 50, 1e-9);
  EXPECT_NEAR(wrap.back().y, 0, 1e-9);
  const kv::Polyline whole = kv::loop_stretch(square, 20, 20, 400);
  double len = 0;
  for (size_t i = 1; i < whole.size(); ++i) len += std::hypot(whole[i].x - whole[i - 1].x, whole[i].y - whole[i - 1].y);
  EXPECT_NEAR(len, 400, 1e-9);
}

TEST(ViewPlan, ReadsSectionsWithTheirStretch) {
  const kv::ViewPlan p = kv::parse_view_plan(square_plan_json(), "square.plan.json");
  ASSERT_EQ(p.sections.size(), 2u);
  EXPECT_EQ(p.sections[1].type, 'C');
  EXPECT_NEAR(p.sections[0].points.front().x, 50, 1e-9);
  EXPECT_EQ(p.links.size(), 3u);
  EXPECT_TRUE(p.complete());
}

TEST(ViewPlan, BadInputNamesTheFileAndTheEntity) {
  try {
    kv::parse_view_plan("{ not json", "a.plan.json");
    FAIL() << "no error";
  } catch (const kerf::formats::InputError& e) {
    EXPECT_EQ(e.file(), "a.plan.json");
    EXPECT_NE(e.where().find("byte"), std::string::npos);
  }
  std::string text = square_plan_json();
  text.replace(text.find("\"type\":\"C\""), 10, "\"type\":\"Q\"");
  try {
    kv::parse_view_plan(text, "b.plan.json");
    FAIL() << "no error";
  } catch (const kerf::formats::InputError& e) {
    EXPECT_EQ(e.where(), "sections[1]");
    EXPECT_NE(e.reason().find("'Q'"), std::string::npos);
  }
  EXPECT_THROW(kv::parse_view_plan(R"({"format":"other","version":1})", "c"), kerf::formats::InputError);
}

TEST(ViewData, LinksTakeTheirRowsInIdOrderAndSectionsTheirTime) {
  // Cut 10 s on section 0, then one link run holding links 0 and 1 (30 + 10 mm), cut 5 s on
  // section 1 with a reversal dwell, then a run for link 2 (50 mm).
  std::vector<TrajectoryRow> rows;
  double t = 0.0;
  for (int i = 0; i < 100; ++i, t += 0.1) rows.push_back(row(t, i * 0.5, 0.0, 0.0, 5.0, 1, 0, 'O'));
  add_link_run(rows, t, 50.0, 41);
  for (int i = 0; i < 20; ++i, t += 0.1) rows.push_back(row(t, 90.0, i * 0.5, 0.0, 5.0, 1, 1, 'C'));
  for (int i = 0; i < 10; ++i, t += 0.1) rows.push_back(row(t, 90.0, 10.0, 0.0, 0.0, 0, 1, 'C'));
  for (int i = 0; i < 20; ++i, t += 0.1) rows.push_back(row(t, 90.0, 10.0 - i * 0.5, 0.0, -5.0, -1, 1, 'C'));
  add_link_run(rows, t, 100.0, 51);
  kerf::formats::Trajectory traj;
  traj.rows = rows;
  const kv::ViewInput in = kv::make_view_input(kv::parse_view_plan(square_plan_json(), "p"), traj, std::nullopt);
  const auto& links = in.plan.links;
  ASSERT_EQ(links.size(), 3u);
  EXPECT_NEAR(links[0].points.front().x, 50.0, 1e-9);
  EXPECT_NEAR(links[0].points.back().x, 80.0, 1.01);
  EXPECT_NEAR(links[1].points.back().x, 90.0, 1e-9);
  EXPECT_NEAR(links[2].points.front().x, 100.0, 1e-9);
  EXPECT_LT(links[0].t1, links[1].t1);
  EXPECT_GT(links[2].t0, links[1].t1);
  EXPECT_NEAR(in.plan.sections[0].time, 10.0, 1e-6);
  EXPECT_NEAR(in.plan.sections[1].time, 5.0, 1e-6);
  ASSERT_EQ(in.stops.size(), 1u);
  EXPECT_TRUE(in.stops[0].reversal);
  EXPECT_NEAR(in.stops[0].t1 - in.stops[0].t0, 1.0, 1e-6);
}

TEST(ViewRunLog, KerfRunLogIsReadByColumnName) {
  const std::string path = write_temp("run.csv",
      "# kerf-run-log 1\n# program p sha256 0\n"
      "t,x_ref,y_ref,theta_ref,x,y,theta,ul_ff,ur_ff,ul,ur,cross_track,solve_ms,status,progress,section,kind\n"
      "0.0,0,0,0,0,0.5,0,0,0,0,0,0.5,1,ok,0.0,0,O\n"
      "0.1,1,0,0,1,4.0,0,0,0,0,0,4.0,1,ok,0.1,0,O\n"
      "0.2,2,0,0,2,-1.0,0,0,0,0,0,-1.0,1,abort_cross_track,0.2,0,O\n"
      "# stopped abort_cross_track: 4 mm off the path\n");
  kerf::formats::Trajectory plan;
  const kv::RunLog log = kv::read_run_log(path, plan);
  EXPECT_EQ(log.kind, kv::RunLogKind::KerfRun);
  ASSERT_EQ(log.samples.size(), 3u);
  EXPECT_TRUE(log.samples[1].has_ref);
  EXPECT_DOUBLE_EQ(log.samples[1].cross_track, 4.0);
  EXPECT_EQ(log.statuses[static_cast<size_t>(log.samples[2].status)], "abort_cross_track");
  EXPECT_EQ(log.stopped, "abort_cross_track: 4 mm off the path");
  ASSERT_FALSE(log.worst.empty());
  EXPECT_DOUBLE_EQ(log.worst[0].cross_track, 4.0);
}

TEST(ViewRunLog, TruthLogIsMeasuredAgainstThePlan) {
  // The plan runs along +x at 10 mm/s; the robot is 3 mm to its left, then 2 mm to its right.
  kerf::formats::Trajectory plan;
  for (int i = 0; i <= 100; ++i) plan.rows.push_back(row(0.1 * i, i * 1.0, 0.0, 0.0, 10.0, 1, 0, 'O'));
  std::string text = "# profile x\nt,x,y,theta,ul,ur,ul_cmd,ur_cmd,mode\n";
  for (int i = 0; i <= 50; ++i)
    text += std::to_string(0.2 * i) + "," + std::to_string(i * 2.0) + "," + (i < 25 ? "3" : "-2") + ",0,0,0,0,0,full\n";
  const kv::RunLog log = kv::read_run_log(write_temp("truth.csv", text), plan);
  EXPECT_EQ(log.kind, kv::RunLogKind::SimTruth);
  ASSERT_EQ(log.samples.size(), 51u);
  EXPECT_NEAR(log.samples[10].cross_track, 3.0, 1e-9);
  EXPECT_NEAR(log.samples[40].cross_track, -2.0, 1e-9);
  EXPECT_NEAR(log.samples[40].progress, 8.0, 1e-9);  // x = 80 mm is the plan at 8 s
  for (size_t i = 1; i < log.samples.size(); ++i) EXPECT_GE(log.samples[i].progress, log.samples[i - 1].progress);
}

TEST(ViewRunLog, BadRowNamesItsLine) {
  const std::string path = write_temp("bad.csv", "t,x,y,theta,ul,ur,ul_cmd,ur_cmd,mode\n0,0,0,0,0,0,0,0,full\n0.01,nan,0,0,0,0,0,0,full\n");
  try {
    kv::read_run_log(path, kerf::formats::Trajectory{});
    FAIL() << "no error";
  } catch (const kerf::formats::InputError& e) {
    EXPECT_EQ(e.where(), "line 3");
    EXPECT_NE(e.reason().find("'x'"), std::string::npos);
  }
  EXPECT_THROW(kv::read_run_log(write_temp("none.csv", "a,b\n1,2\n"), kerf::formats::Trajectory{}), kerf::formats::InputError);
}

TEST(ViewPage, DataBlockIsSafeJsonAndThePageNeedsNoNetwork) {
  kerf::formats::Trajectory traj;
  traj.rows = circle_rows();
  const std::string evil = "</script><script>alert(1)</script>";
  const kv::ViewInput in = kv::make_view_input(kv::parse_view_plan(square_plan_json(evil), "p"), traj, std::nullopt);
  const std::string html = kv::render_view(in);
  const std::string open = "<script type=\"application/json\" id=\"kerf-data\">";
  const size_t a = html.find(open);
  ASSERT_NE(a, std::string::npos);
  const size_t b = html.find("</script>", a);
  const nlohmann::json data = nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
  EXPECT_EQ(data["sections"].size(), 2u);
  EXPECT_EQ(data["warnings"][0], evil);
  EXPECT_EQ(data["traj"]["t"].size(), in.rows.size());
  EXPECT_EQ(data["traj"]["kind"].get<std::string>().size(), in.rows.size());
  EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos);
  // Nothing is fetched: no external script, style, image or font.
  for (const char* ref : {"src=\"http", "href=\"http", "url(http", "@import", "fetch(", "XMLHttpRequest"})
    EXPECT_EQ(html.find(ref), std::string::npos) << ref;
  EXPECT_EQ(html.find("<!--KERF-"), std::string::npos);
  EXPECT_EQ(html.find("/*KERF-"), std::string::npos);
}

TEST(ViewPage, BytesThatAreNotUtf8AreReplacedNotRefused) {
  const kv::ViewInput in = kv::make_view_input(kv::parse_view_plan(square_plan_json(), "p"), std::nullopt, std::nullopt);
  kv::ViewInput bad = in;
  bad.warnings.push_back("layer \xe9paisseur skipped");  // Latin-1, as an old DXF may hold
  const nlohmann::json data = nlohmann::json::parse(kv::view_data_json(bad));
  EXPECT_NE(data["warnings"].back().get<std::string>().find("paisseur"), std::string::npos);
}
