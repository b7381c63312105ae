// The reading rules through the real `kerf`: --loops region (default) and as-drawn, and
// --open-chains skip, for plan and check. `kerf check --against` reads the drawing with the
// same rules, so it catches a plan made under the other one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/process.hpp"

namespace {

namespace fs = std::filesystem;

kerf::test::ProcessResult kerf_run(const std::string& args) {
  return kerf::test::run_process(std::string(KERF_EXE) + " " + args);
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(KERF_BINARY_DIR) / "loop_rules_cli_test" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// One filled path: a 300 mm square and a 100 mm square inside, drawn the same way round.
// Filled (nonzero) that is one solid square; as drawn (nesting depth) a square with a hole.
std::string nested_squares(const fs::path& dir) {
  const fs::path p = dir / "nested.svg";
  std::ofstream(p) << R"(<svg xmlns="http://www.w3.org/2000/svg" width="400mm" height="400mm" viewBox="0 0 400 400">
<path d="M 0 0 H 300 V 300 H 0 Z M 100 100 H 200 V 200 H 100 Z"/>
</svg>
)";
  return p.string();
}

TEST(LoopRules, CheckCatchesAPlanMadeUnderTheOtherRule) {
  const fs::path dir = scratch("other_rule");
  const std::string svg = nested_squares(dir);
  const auto as_drawn = kerf_run("plan " + svg + " --loops as-drawn --rmin 20 --formats traj -o " + (dir / "as_drawn").string());
  ASSERT_NE(as_drawn.status, 1) << as_drawn.out;
  ASSERT_NE(as_drawn.status, 2) << as_drawn.out;
  const std::string traj = (dir / "as_drawn" / "nested.traj.csv").string();
  // Checked under the rule it was made with: passes.
  const auto same = kerf_run("check " + traj + " --against " + svg + " --loops as-drawn");
  EXPECT_EQ(same.status, 0) << same.out;
  // Checked against the filled region (the default): cutting the hole enters the solid part.
  const auto other = kerf_run("check " + traj + " --against " + svg);
  EXPECT_EQ(other.status, 1) << other.out;
}

TEST(LoopRules, OpenChainsSkipPlansTheClosedLoops) {
  const fs::path dir = scratch("skip");
  const fs::path svg = dir / "stray.svg";
  std::ofstream(svg) << R"(<svg xmlns="http://www.w3.org/2000/svg" width="400mm" height="400mm" viewBox="0 0 400 400">
<g fill="none" stroke="black"><rect x="0" y="0" width="300" height="300"/><path d="M 320 0 L 380 200"/></g>
</svg>
)";
  const auto refused = kerf_run("plan " + svg.string() + " --formats traj -o " + dir.string());
  EXPECT_EQ(refused.status, 1) << refused.out;
  EXPECT_NE(refused.out.find("open subpath"), std::string::npos) << refused.out;
  const auto skipped = kerf_run("plan " + svg.string() + " --open-chains skip --formats traj -o " + dir.string());
  EXPECT_NE(skipped.status, 1) << skipped.out;
  EXPECT_NE(skipped.out.find("warning: skipped open chain from"), std::string::npos) << skipped.out;
  EXPECT_NE(skipped.out.find("(320, 0) mm"), std::string::npos) << skipped.out;
  EXPECT_NE(skipped.out.find("(380, -200) mm"), std::string::npos) << skipped.out;
  const auto info = kerf_run("info " + svg.string() + " --open-chains skip");
  EXPECT_EQ(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("1 loop"), std::string::npos) << info.out;
}

}  // namespace
