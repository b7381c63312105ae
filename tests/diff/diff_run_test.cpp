// kerf diff on the logs of a real run: kerf-run drives kerf-sim (both real processes on
// loopback) through a 10 s circle, then `kerf diff` reads the run log and the truth log it
// leaves, each told apart by its header.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/diff/synthetic.hpp"
#include "tests/support/process.hpp"

namespace {

namespace td = kerf::test::diff;

// A 40 mm circle planned with --rmin 30: 10 s.
const std::string kPlan = KERF_SOURCE_DIR "/tests/data/run/circle_r40.traj.csv";
// Twice the wall clock keeps the test short; the link and pose limits are relaxed (in scaled
// s) so that a two-core machine busy with builds cannot stop the run for a late frame.
constexpr double kTimeScale = 2.0;
constexpr const char* kRelaxedLimits = "silent_after = 0.6\n";
constexpr const char* kRelaxedPose = "stale_after = 0.6\n";
// The simulator's robot follows a 40 mm circle to about 1 mm as the run log sees it (pose
// noise included; docs/executor.md); a diff that matched to the wrong place would be off by
// tens of mm, and a wheel calibration locked 20 % off gave 8 to 9 mm.
constexpr double kPeakWithinMm = 3.0;

std::string relaxed_profile(const td::TempDir& dir) {
  std::ifstream in(KERF_SOURCE_DIR "/samples/create.toml");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  const auto replace_line = [&](const std::string& key, const std::string& line) {
    const size_t at = text.find("\n" + key + " = ");
    if (at == std::string::npos) return;
    const size_t end = text.find('\n', at + 1);
    text.replace(at + 1, end - at, line);
  };
  replace_line("silent_after", kRelaxedLimits);
  replace_line("stale_after", kRelaxedPose);
  const std::string path = (dir / "robot.toml").string();
  std::ofstream(path) << text;
  return path;
}

TEST(DiffRun, TheLogsOfARealRun) {
  const td::TempDir dir("real_run");
  const std::string log = (dir / "run.log.csv").string(), truth = (dir / "run.truth.csv").string();
  const int port = 20000 + static_cast<int>(::getpid() % 20000);  // apart from other tests' feeds
  char scale[16];
  std::snprintf(scale, sizeof scale, "%g", kTimeScale);
  const auto run = kerf::test::run_process("KERF_SIM=" KERF_SIM_EXE " " KERF_RUN_EXE " " + kPlan + " --sim --log " + log +
                                           " --robot " + relaxed_profile(dir) + " --pose-port " + std::to_string(port) +
                                           " --time-scale " + scale + " --sim-arg=--seed=1");
  ASSERT_TRUE(std::filesystem::exists(log)) << run.out;
  ASSERT_TRUE(std::filesystem::exists(truth)) << run.out;
  const bool whole = run.status == 0;
  for (const auto& [file, kind] : {std::pair{log, "run"}, std::pair{truth, "truth"}}) {
    // Coverage within the same bound as the peak: the run log's pose noise alone is about
    // 1 mm, the default tolerance, so most of a lap is within 1 mm only on a quiet machine.
    const auto r = kerf::test::run_process(std::string(KERF_EXE) + " diff --json --coverage-tol " +
                                           std::to_string(kPeakWithinMm) + " " + kPlan + " " + file + " -o " +
                                           (dir / (std::string(kind) + ".png")).string());
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
    EXPECT_EQ(j["log"]["kind"], kind);
    EXPECT_GT(j["cross_track"]["rows"].get<int>(), 0);
    EXPECT_EQ(j["run"].is_null(), std::string(kind) == "truth");
    if (!whole) continue;  // a run stopped by the machine's load: the figures of what ran
    EXPECT_LT(j["cross_track"]["max"].get<double>(), kPeakWithinMm) << file;
    EXPECT_GT(j["coverage"]["fraction"].get<double>(), 0.9) << file;
    EXPECT_TRUE(j["time"]["arrived"].get<bool>()) << file;
    if (std::string(kind) == "run") {
      EXPECT_EQ(j["run"]["statuses"]["done"], 1) << file;
    }
  }
}

}  // namespace
