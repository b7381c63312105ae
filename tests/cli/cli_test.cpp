// The `kerf` command as users run it: exit statuses (docs/design.md, Contracts), one clear message per bad
// input, and nothing half-written or clobbered.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"
#include "tests/support/tolerances.hpp"

namespace fs = std::filesystem;
// The real kerf binary, as users run it.
kerf::test::ProcessResult run_kerf(const std::string& args) {
  return kerf::test::run_process(std::string(KERF_EXE) + " " + args);
}

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kerf_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(Cli, HelpAndUsage) {
  EXPECT_EQ(run_kerf("--help").status, 0);
  for (const char* sub : {"info", "plan", "check"}) {
    const auto r = run_kerf(std::string(sub) + " --help");
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
  EXPECT_EQ(run_kerf("").status, 2);
  EXPECT_EQ(run_kerf("plan --no-such-option samples/square.svg").status, 2);
  EXPECT_EQ(run_kerf("plan samples/square.svg --rmin -4").status, 2);
  // Two inputs with one stem would overwrite each other's outputs.
  const auto clash = run_kerf("plan samples/square.svg samples/square.dxf -o /tmp");
  EXPECT_EQ(clash.status, 2);
  EXPECT_NE(clash.out.find("separate folders"), std::string::npos) << clash.out;
}

TEST(Cli, InfoJsonReportsLoopsInMm) {
  const auto r = run_kerf("info --json samples/square.dxf samples/square.svg");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 2u);
  for (const auto& f : j["files"]) {
    ASSERT_EQ(f["loops"].size(), 1u);
    const auto& loop = f["loops"][0];
    EXPECT_NEAR(loop["area"].get<double>(), 360000.0, 360000.0 * kerf::test::kTightRelative);
    EXPECT_NEAR(loop["length"].get<double>(), 2400.0, 2400.0 * kerf::test::kTightRelative);
    EXPECT_FALSE(loop["hole"].get<bool>());
    const auto& b = loop["bbox"];
    EXPECT_NEAR(b[0].get<double>(), 0.0, kerf::test::kBBoxMm);
    EXPECT_NEAR(b[3].get<double>(), 600.0, kerf::test::kBBoxMm);
  }
}

TEST(Cli, EveryBadInputGetsOneMessageAndStatusOne) {
  size_t files = 0;
  for (const char* dir : {"tests/data/dxf", "tests/data/svg", "tests/data/mesh"}) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string path = e.path().string();
      const auto r = run_kerf("info " + path);
      // A few files in the mesh folder are good drawings kept for reader tests.
      if (r.status == 0) continue;
      ++files;
      EXPECT_EQ(r.status, 1) << path << ": " << r.out;
      EXPECT_NE(r.out.find(path), std::string::npos) << "message names the file: " << r.out;
      EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line: " << r.out;
    }
  }
  EXPECT_GE(files, 25u);
  const auto missing = run_kerf("info no/such/drawing.dxf");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.out.find("no such file"), std::string::npos);
}

TEST(Cli, PlanStatusesAndOutputs) {
  const fs::path out = fresh_dir("plan");
  const auto ok = run_kerf("plan samples/square.svg -o " + out.string());
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_TRUE(fs::exists(out / "square.traj.csv"));
  EXPECT_TRUE(fs::exists(out / "square.plan.json"));
  EXPECT_NE(ok.out.find("built-in default profile"), std::string::npos);
  // Holes too small for the blade: planned, unreachable stretches reported, status 3.
  const auto partial = run_kerf("plan samples/plate_holes.dxf -o " + out.string());
  EXPECT_EQ(partial.status, 3) << partial.out;
  EXPECT_NE(partial.out.find("unreachable"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(out / "plate_holes.plan.json"));
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_FALSE(j["unreachable"].empty());
  // A bad input among good ones: status 1, the good ones still written.
  const auto mixed = run_kerf("plan -j 2 samples/square.dxf tests/data/dxf/open_chain.dxf -o " + out.string());
  EXPECT_EQ(mixed.status, 1) << mixed.out;
  EXPECT_TRUE(fs::exists(out / "square.plan.json"));
  EXPECT_FALSE(fs::exists(out / "open_chain.plan.json"));
  EXPECT_FALSE(fs::exists(out / "open_chain.traj.csv"));
}

// A plate of many holes too small to turn in: the first ten warnings are printed, the rest
// counted, and every one is in plan.json.
TEST(Cli, ManyWarningsArePrintedTenAndCounted) {
  const fs::path out = fresh_dir("warnings");
  std::ofstream svg(out / "holes.svg");
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400mm\" height=\"100mm\" viewBox=\"0 0 400 100\">"
         "<path fill-rule=\"evenodd\" d=\"M 0 0 H 400 V 100 H 0 Z";
  for (int i = 0; i < 15; ++i) svg << " M " << 20 + 25 * i << " 50 h 3 v 3 h -3 Z";
  svg << "\"/></svg>";
  svg.close();
  const auto r = run_kerf("plan --formats json " + (out / "holes.svg").string() + " -o " + out.string());
  const auto j = nlohmann::json::parse(slurp(out / "holes.plan.json"));
  const size_t warnings = j["warnings"].size();
  ASSERT_GT(warnings, 10u) << r.out;
  size_t printed = 0;
  for (size_t at = 0; (at = r.out.find("\n  warning: loop", at)) != std::string::npos; ++at) ++printed;
  EXPECT_EQ(printed, 10u) << r.out;
  EXPECT_NE(r.out.find("... and " + std::to_string(warnings - 10) + " more warnings in "), std::string::npos) << r.out;
}

TEST(Cli, FailedPlanNeverClobbersEarlierOutput) {
  const fs::path out = fresh_dir("clobber");
  // An earlier good result under the stem of a file that is now bad.
  fs::copy_file("tests/data/dxf/truncated.dxf", out / "drawing.dxf");
  std::ofstream(out / "drawing.plan.json") << "earlier";
  const auto r = run_kerf("plan " + (out / "drawing.dxf").string() + " -o " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(slurp(out / "drawing.plan.json"), "earlier");
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left " << e.path();
}

TEST(Cli, PlannedTrajectoryPassesCheck) {
  const fs::path out = fresh_dir("check");
  ASSERT_EQ(run_kerf("plan samples/cardioid.svg -o " + out.string()).status % 3, 0);
  const auto r = run_kerf("check " + (out / "cardioid.traj.csv").string() + " --against samples/cardioid.svg");
  EXPECT_EQ(r.status, 0) << r.out;
}

TEST(Cli, PilotHolesAutoCompletesThePlanAndTheCheckAgrees) {
  const fs::path out = fresh_dir("pilot_auto");
  const std::string in = "samples/square_in_square.svg";
  EXPECT_EQ(run_kerf("plan " + in + " -o " + out.string() + " --formats json -q").status, 3);
  const auto r = run_kerf("plan " + in + " -o " + out.string() + " --formats traj,json --pilot-holes auto");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("pilot holes drilled (radius 5.0 mm)"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(out / "square_in_square.plan.json"));
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["parameters"]["pilot_holes"], "auto");
  ASSERT_FALSE(j["pilot_holes"].empty());
  for (const auto& h : j["pilot_holes"]) EXPECT_TRUE(h["used"].get<bool>());
  const auto c = run_kerf("check " + (out / "square_in_square.traj.csv").string() + " --against " + in);
  EXPECT_EQ(c.status, 0) << c.out;
  EXPECT_EQ(run_kerf("plan " + in + " -o " + out.string() + " --pilot-hole-radius -1").status, 2);
}
