// `kerf diff` through the real kerf binary: exit statuses (0 figures, 1 bad input or
// --max-error exceeded, 2 usage), --json that parses with the overall figures first, plots
// written whole and never clobbered by a failed run, warnings for truncated logs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "formats/trajectory.hpp"
#include "tests/diff/synthetic.hpp"
#include "tests/support/process.hpp"

namespace {

namespace fs = std::filesystem;
namespace td = kerf::test::diff;

constexpr double kKnownMm = 0.05;  // the target for synthetic cases

kerf::test::ProcessResult kerf(const std::string& args) {
  return kerf::test::run_process(std::string(KERF_EXE) + " diff " + args);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A 120 mm circle, and a truth log 2 mm outside it on the plan's clock.
struct Case {
  td::TempDir dir;
  std::string plan, log;
  explicit Case(const std::string& name) : dir(name) {
    const auto traj = td::plan_along(td::circle(120.0), 0.0, 2.0 * M_PI, 26.6, 0.05);
    plan = (dir / "circle.traj.csv").string();
    log = (dir / "circle.truth.csv").string();
    kerf::formats::write_trajectory(plan, traj);
    std::vector<td::SynthRow> rows;
    for (double t = 0.0; t <= traj.rows.back().t; t += 0.01) {
      td::Pose p = td::plan_pose(traj, t);
      p.x += std::sin(p.theta) * 2.0;  // right of the heading: outside
      p.y -= std::cos(p.theta) * 2.0;
      rows.push_back({t, p, 26.6, 26.6, 26.0, 27.0});
    }
    td::write_truth_log(log, rows);
  }
  std::string args() const { return plan + " " + log; }
};

TEST(DiffCli, TextFiguresWithUnits) {
  const Case c("text");
  const auto r = kerf(c.args());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("kerf-sim truth log"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cross-track  max 2.0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" mm"), std::string::npos);
  EXPECT_NE(r.out.find("radial about"), std::string::npos) << r.out;
}

TEST(DiffCli, JsonParsesWithTheOverallFiguresFirst) {
  const Case c("json");
  const auto r = kerf("--json " + c.args());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::ordered_json::parse(r.out);
  EXPECT_EQ(j.begin().key(), "cross_track");
  EXPECT_NEAR(j["cross_track"]["max"].get<double>(), 2.0, kKnownMm);
  EXPECT_NEAR(j["cross_track"]["rms"].get<double>(), 2.0, kKnownMm);
  EXPECT_NEAR(j["cross_track"]["p95"].get<double>(), 2.0, kKnownMm);
  EXPECT_LT(j["along_track"]["max"].get<double>(), 0.05);
  EXPECT_LT(j["heading"]["max"].get<double>(), 1e-3);
  ASSERT_EQ(j["sections"].size(), 1u);
  EXPECT_EQ(j["sections"][0]["kind"], "O");
  EXPECT_NEAR(j["radial"]["radius"].get<double>(), 120.0, kKnownMm);
  EXPECT_NEAR(j["radial"]["mean"].get<double>(), 2.0, kKnownMm);
  EXPECT_TRUE(j["run"].is_null());
  EXPECT_EQ(j["log"]["kind"], "truth");
  EXPECT_TRUE(j["max_error"].is_null());
  EXPECT_TRUE(j["time"]["arrived"].get<bool>());
}

TEST(DiffCli, MaxErrorSetsTheExitStatus) {
  const Case c("max_error");
  EXPECT_EQ(kerf("--max-error 1.5 " + c.args()).status, 1);
  EXPECT_EQ(kerf("--max-error 2.5 " + c.args()).status, 0);
  const auto r = kerf("--json --max-error 1.5 " + c.args());
  EXPECT_EQ(r.status, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["max_error"]["exceeded"].get<bool>());
}

TEST(DiffCli, UsageErrorsAreStatusTwo) {
  const Case c("usage");
  EXPECT_EQ(kerf("").status, 2);
  EXPECT_EQ(kerf(c.plan).status, 2);
  EXPECT_EQ(kerf(c.args() + " -o " + (c.dir / "plot.gif").string()).status, 2);
  EXPECT_EQ(kerf(c.args() + " --max-error -1").status, 2);
  EXPECT_EQ(kerf("--help").status, 0);
}

TEST(DiffCli, PlotsAreWrittenInEachFormat) {
  const Case c("plots");
  for (const char* ext : {"svg", "pdf", "png"}) {
    const fs::path out = c.dir / (std::string("plot.") + ext);
    const auto r = kerf(c.args() + " -o " + out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    const std::string bytes = slurp(out);
    const std::string e = ext;
    if (e == "svg") {
      EXPECT_EQ(bytes.rfind("<?xml", 0), 0u);
      EXPECT_NE(bytes.find("</svg>"), std::string::npos);
    } else if (e == "pdf") {
      EXPECT_EQ(bytes.rfind("%PDF", 0), 0u);
    } else {
      EXPECT_EQ(bytes.substr(1, 3), "PNG");
    }
  }
}

TEST(DiffCli, BadInputIsStatusOneAndClobbersNothing) {
  const Case c("bad");
  const fs::path plot = c.dir / "plot.svg";
  std::ofstream(plot) << "old";
  // The plan given twice: the second is a trajectory, not a log.
  const auto r = kerf(c.plan + " " + c.plan + " -o " + plot.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(c.plan + ": line 3: not a kerf-run log or a kerf-sim truth log: a kerf trajectory, not a log"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(plot), "old");
  // A log given as the plan.
  const auto swapped = kerf(c.log + " " + c.plan);
  EXPECT_EQ(swapped.status, 1);
  EXPECT_NE(swapped.out.find(c.log + ": line 1:"), std::string::npos) << swapped.out;
  // A log with its header and no row: nothing to compare is bad input, and no plot.
  const fs::path empty = c.dir / "empty.truth.csv";
  std::ofstream(empty) << "t,x,y,theta,ul,ur,ul_cmd,ur_cmd,mode\n";
  const auto none = kerf(c.plan + " " + empty.string() + " -o " + plot.string());
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.out.find("no row with a pose"), std::string::npos) << none.out;
  EXPECT_EQ(slurp(plot), "old");
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(c.dir.path())) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 4u);  // plan, log, the empty log, the old plot: no temporary left behind
}

TEST(DiffCli, ATruncatedLogIsReadWithAWarning) {
  const Case c("truncated");
  const std::string whole = slurp(c.log);
  std::ofstream(c.log, std::ios::binary) << whole.substr(0, whole.size() - 7);
  const auto r = kerf(c.args());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("warning: " + c.log + ": line "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cut off"), std::string::npos) << r.out;
}

TEST(DiffCli, RunLogStatusesAndStops) {
  const Case c("runlog");
  const auto traj = kerf::formats::read_trajectory(c.plan);
  std::vector<td::SynthRow> rows;
  for (double t = 0.0; t <= 10.0; t += 0.05) rows.push_back({t, td::plan_pose(traj, t), 10.0, 11.0, 10.5, 11.5, 4.0});
  rows[5].status = "solve_failed";
  rows.back().status = "pose_stale";
  const std::string log = (c.dir / "run.log.csv").string();
  td::write_run_log(log, rows, {"# stopped pose_stale: no pose for 0.50 s"});
  const auto r = kerf(c.plan + " " + log + " -o " + (c.dir / "run.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("solve_failed 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stopped: pose_stale: no pose for 0.50 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("solve time: p50 4.00 ms"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did not reach the end"), std::string::npos) << r.out;
  // The run log names another program (sha256 0000): said, but not an error.
  EXPECT_NE(r.out.find("warning: " + log + " ran plan.traj.csv"), std::string::npos) << r.out;
}

}  // namespace
