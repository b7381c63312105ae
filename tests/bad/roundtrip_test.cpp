// What kerf writes, kerf reads: every sample, and the edge cases, planned with every output,
// then read back by kerf's own commands: kerf check reads S.traj.csv and S.plan.json against
// the drawing, kerf report and kerf view read S.plan.json and S.traj.csv. None of them may
// refuse what kerf plan wrote. Edge cases: a plan with unreachable holes and pilot holes; a
// trajectory with no rows (what kerf plan writes when nothing is reachable) and with one row,
// made by cutting a planned trajectory's rows, as write_trajectory would write them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <ostream>

#include "tests/support/process.hpp"

namespace kerf::test {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name;
  std::string input;  // relative to the source folder
  std::string flags;  // extra kerf plan flags
  int keep_rows = -1;  // >= 0: cut the trajectory to this many rows before reading it back
  std::string read_flags = "";  // reader flags kerf check needs too
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* s : {"blob.svg", "bracket.3mf", "bracket.stl", "cardioid.dxf", "cardioid.svg", "circle_r120.svg",
                        "disc.obj", "keyhole.svg", "plate_holes.dxf", "puck.ply", "rounded_cut.dxf",
                        "sheet_inches.dxf", "square.dxf", "square.svg", "square_in_square.svg", "units_inches.svg",
                        "wedge.stl"})
    out.push_back({fs::path(s).stem().string() + "_" + fs::path(s).extension().string().substr(1),
                   std::string("samples/") + s, "", -1, std::string(s) == "sheet_inches.dxf" ? "--layer CUT" : ""});
  const std::string holes = "tests/data/svg/square_four_tiny_holes.svg";
  out.push_back({"unreachable_holes", holes, "--rmin 5", -1});
  out.push_back({"pilot_holes", holes, "--rmin 5 --pilot-holes auto", -1});
  out.push_back({"no_rows", "samples/square.svg", "", 0});
  out.push_back({"one_row", "samples/square.svg", "", 1});
  return out;
}

class RoundTrip : public ::testing::TestWithParam<Case> {};

// Keeps the header (magic, metadata, column names) and the first `keep` rows.
void cut_rows(const std::string& path, size_t keep) {
  std::ifstream in(path);
  std::string kept, line;
  size_t rows = 0;
  bool header_done = false;
  while (std::getline(in, line)) {
    if (header_done && rows++ >= keep) break;
    if (line.rfind("t,x,y", 0) == 0) header_done = true;
    kept += line + "\n";
  }
  in.close();
  std::ofstream(path, std::ios::binary | std::ios::trunc) << kept;
}

ProcessResult kerf(const std::string& args) {
  return run_process(std::string("cd ") + KERF_SOURCE_DIR + " && " + KERF_EXE + " " + args);
}

TEST_P(RoundTrip, EveryOutputIsReadBackByKerf) {
  const Case& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("kerf-roundtrip-" + std::to_string(::getpid()) + "-" + c.name);
  fs::remove_all(dir);
  const ProcessResult plan =
      kerf("plan " + c.input + " -o " + dir.string() + " --formats traj,gcode,json,svg,pdf,png,html -q " + c.flags +
           " " + c.read_flags);
  ASSERT_TRUE(plan.status == 0 || plan.status == 3) << plan.out;
  const std::string stem = (dir / fs::path(c.input).stem()).string();
  for (const char* ext : {".traj.csv", ".gcode", ".plan.json", ".svg", ".pdf", ".png", ".html"})
    EXPECT_TRUE(fs::exists(stem + ext)) << ext;

  if (c.keep_rows >= 0) cut_rows(stem + ".traj.csv", static_cast<size_t>(c.keep_rows));

  // kerf check passes every plan as written (unreachable stretches are excluded by plan.json);
  // a cut trajectory fails its coverage check (1), but its files must still be read: no
  // reader message naming them.
  const ProcessResult check = kerf("check " + stem + ".traj.csv --against " + c.input + " --plan " + stem + ".plan.json " + c.read_flags);
  EXPECT_EQ(check.status, c.keep_rows >= 0 ? 1 : 0) << check.out;
  EXPECT_EQ(check.out.find(stem + ".traj.csv: "), std::string::npos) << check.out;
  EXPECT_EQ(check.out.find(stem + ".plan.json: "), std::string::npos) << check.out;

  const fs::path again = dir / "again";
  const ProcessResult report = kerf("report " + stem + ".plan.json -o " + again.string() + " --formats svg,pdf,png");
  EXPECT_EQ(report.status, 0) << report.out;
  const ProcessResult view = kerf("view " + stem + ".plan.json -o " + (again / "view.html").string());
  EXPECT_EQ(view.status, 0) << view.out;
  EXPECT_TRUE(fs::exists(again / "view.html"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Samples, RoundTrip, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace kerf::test
