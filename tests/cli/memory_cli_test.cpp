// --max-memory on every kerf command that reads user files (src/cli/memory_option.hpp): a
// limit far below what the command needs ends in the one "out of memory" error naming the
// file, exit status 1, and no output file. Also: `kerf info` refuses the points-limit files of
// tests/bad/ as `kerf plan` does (their expectations there).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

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
