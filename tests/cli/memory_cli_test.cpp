// --max-memory on every kerf command that reads user files (src/cli/memory_option.hpp): a
// limit far below what the command needs ends in the one "out of memory" error naming the
// file, exit status 1, and no output file. Also: `kerf info` refuses the points-limit files of
// tests/bad/ as `kerf plan` does (their expectations there).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/process.hpp"

namespace {

namespace fs = std::filesystem;

// Far below the address space kerf has mapped before it reads anything (its shared libraries
// alone take tens of MiB): every sizeable allocation after the limit is applied fails.
const std::string kTiny = " --max-memory 4M";

kerf::test::ProcessResult kerf(const std::string& args) {
  return kerf::test::run_process(std::string("cd ") + KERF_SOURCE_DIR + " && " + KERF_EXE + " " + args);
}

class MaxMemory : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    plans_ = fs::temp_directory_path() / ("kerf_memory_plans_" + std::to_string(::getpid()));
    fs::remove_all(plans_);
    const auto r = kerf("plan samples/square.svg --formats traj,json -q -o " + plans_.string());
    ASSERT_EQ(r.status, 0) << r.out;
  }
  static void TearDownTestSuite() { fs::remove_all(plans_); }

  void SetUp() override {
    out_ = fs::temp_directory_path() / ("kerf_memory_out_" + std::to_string(::getpid()));
    fs::remove_all(out_);
    fs::create_directories(out_);
  }
  void TearDown() override { fs::remove_all(out_); }

  // Runs `kerf ARGS --max-memory 4M`: status 1, the one message for `file`, nothing in out_.
  void expect_out_of_memory(const std::string& command, const std::string& args, const std::string& file) {
    const auto r = kerf(command + " " + args + kTiny);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("kerf " + command + ": " + (command == "plan" ? "error: " : "") + file +
                         ": out of memory: it needs more than --max-memory allows\n"),
              std::string::npos)
        << r.out;
    EXPECT_TRUE(fs::is_empty(out_)) << command << " wrote " << fs::directory_iterator(out_)->path();
  }

  std::string plan_json() const { return (plans_ / "square.plan.json").string(); }
  std::string traj() const { return (plans_ / "square.traj.csv").string(); }

  static fs::path plans_;
  fs::path out_;
};

fs::path MaxMemory::plans_;

TEST_F(MaxMemory, Info) { expect_out_of_memory("info", "samples/cardioid.svg", "samples/cardioid.svg"); }

TEST_F(MaxMemory, Plan) {
  expect_out_of_memory("plan", "samples/cardioid.svg -o " + out_.string(), "samples/cardioid.svg");
}

TEST_F(MaxMemory, Check) {
  expect_out_of_memory("check", traj() + " --against samples/square.svg", traj());
}

TEST_F(MaxMemory, Report) {
  expect_out_of_memory("report", plan_json() + " -o " + out_.string(), plan_json());
}

TEST_F(MaxMemory, View) {
  expect_out_of_memory("view", plan_json() + " -o " + (out_ / "square.html").string(), plan_json());
}

TEST_F(MaxMemory, Diff) {
  // A plan against itself as the log would do; it is refused while the plan is read.
  expect_out_of_memory("diff", traj() + " tests/bad/runlog/header_only.log -o " + (out_ / "d.svg").string(), traj());
}

TEST_F(MaxMemory, TheSameOptionEverywhere) {
  for (const char* command : {"info", "plan", "check", "report", "view", "diff"}) {
    const auto help = kerf(std::string(command) + " --help");
    EXPECT_NE(help.out.find("--max-memory"), std::string::npos) << command;
    const auto bad = kerf(std::string(command) + " --max-memory lots --help");
    EXPECT_EQ(bad.status, 2) << command << ": " << bad.out;
    EXPECT_NE(bad.out.find("'lots' is not a size like 4G, 512M or 0"), std::string::npos) << bad.out;
  }
  // A generous limit changes nothing.
  const auto ok = kerf("info samples/square.svg --max-memory 8G");
  EXPECT_EQ(ok.status, 0) << ok.out;
}

// The DXF reader runs a second thread on a large drawing; under a limit that leaves no room for
// the thread's stack it reads on one (a limit of 136 to 144 MiB once ended `kerf info` in
// std::terminate). Every limit from too little to enough: the drawing is read (planned), or
// refused in the one message.
TEST_F(MaxMemory, ALargeDxfUnderEveryLimitIsReadOrRefused) {
  const std::string path = (out_ / "squares.dxf").string();
  {
    std::ofstream f(path);
    f << "0\nSECTION\n2\nENTITIES\n";
    for (int i = 0; i < 10000; ++i) {  // 40 000 LINEs, 3.2 MB: past both thresholds of the split
      const double x = (i % 100) * 30.0, y = (i / 100) * 30.0;
      const double c[5][2] = {{x, y}, {x + 20, y}, {x + 20, y + 20}, {x, y + 20}, {x, y}};
      for (int k = 0; k < 4; ++k)
        f << "0\nLINE\n8\n0\n10\n" << c[k][0] << "\n20\n" << c[k][1] << "\n11\n" << c[k + 1][0]
          << "\n21\n" << c[k + 1][1] << "\n";
    }
    f << "0\nENDSEC\n0\nEOF\n";
  }
  int read = 0, refused = 0;
  for (int mib = 100; mib <= 220; mib += 4) {
    const auto r = kerf("info " + path + " --max-memory " + std::to_string(mib) + "M");
    if (r.status == 0) {
      ++read;
      EXPECT_NE(r.out.find("10000 loops"), std::string::npos) << mib << " MiB: " << r.out;
    } else {
      ++refused;
      EXPECT_EQ(r.status, 1) << mib << " MiB: " << r.out;
      EXPECT_EQ(r.out, "kerf info: " + path + ": out of memory: it needs more than --max-memory allows\n")
          << mib << " MiB";
    }
  }
  EXPECT_GT(read, 0);
  EXPECT_GT(refused, 0);

  // kerf plan's own threads too (the planner's coverage report, the outputs, -j 2): with the
  // 3 MB drawing, a limit from 136 to 144 MiB once ended it in "Resource temporarily
  // unavailable". Two samples side by side, around where they begin to fit: each file is
  // planned or refused as out of memory.
  int planned = 0;
  for (int mib = 86; mib <= 116; mib += 2) {
    fs::remove_all(out_ / "plans");
    const auto r = kerf("plan -q -j 2 --formats traj,json,svg samples/plate_holes.dxf samples/keyhole.svg -o " +
                        (out_ / "plans").string() + " --max-memory " + std::to_string(mib) + "M");
    if (r.status == 0 || r.status == 3) {
      ++planned;
      continue;
    }
    EXPECT_EQ(r.status, 1) << mib << " MiB: " << r.out;
    std::istringstream lines(r.out);
    // The report's renderer words its own ("report: cannot finish the surface: out of memory").
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("kerf plan: error: ", 0) != 0) continue;
      EXPECT_NE(line.find("out of memory"), std::string::npos) << mib << " MiB: " << line;
    }
  }
  EXPECT_GT(planned, 0);
}

TEST(PointsLimit, InfoRefusesWhatPlanRefuses) {
  for (const char* file : {"tests/bad/svg/huge_cubics.svg", "tests/bad/dxf/huge_circle.dxf"}) {
    const auto r = kerf(std::string("info ") + file + " --chord-tol 0.00001");
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_EQ(r.out.rfind(std::string("kerf info: ") + file + ": ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("the drawing flattens to more than 1500000 points at this chord tolerance (kerf's limit)\n"),
              std::string::npos)
        << r.out;
  }
}

}  // namespace
