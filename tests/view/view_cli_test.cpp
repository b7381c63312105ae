// The real `kerf view` and `kerf plan --formats html`: pages written beside the plan or where
// -o says, atomically; bad input gets one message, status 1 and no page.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/process.hpp"

namespace fs = std::filesystem;

namespace {

struct Dir {
  fs::path path;
  explicit Dir(const std::string& name) : path(fs::temp_directory_path() / ("kerf-view-cli-" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

kerf::test::ProcessResult kerf(const std::string& args) { return kerf::test::run_process(std::string(KERF_EXE) + " " + args); }

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string sample(const std::string& name) { return std::string(KERF_SOURCE_DIR) + "/samples/" + name; }

TEST(ViewCli, PlanWritesTheViewerBesideTheOthers) {
  Dir dir("plan");
  const auto p = kerf("plan " + sample("square.svg") + " --formats traj,json,html -o " + dir.path.string());
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("square.{traj.csv,plan.json,html}"), std::string::npos) << p.out;
  const std::string html = read(dir.file("square.html"));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("id=\"kerf-data\""), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir.path))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
}

TEST(ViewCli, ViewWritesBesideThePlanOrWhereTold) {
  Dir dir("view");
  ASSERT_EQ(kerf("plan " + sample("square.svg") + " --formats traj,json -o " + dir.path.string()).status, 0);
  const auto v = kerf("view " + dir.file("square.plan.json"));
  ASSERT_EQ(v.status, 0) << v.out;
  EXPECT_TRUE(fs::exists(dir.file("square.html")));
  const auto o = kerf("view " + dir.file("square.plan.json") + " -o " + dir.file("other.html"));
  ASSERT_EQ(o.status, 0) << o.out;
  // The same plan gives the same page, whichever way it is written.
  EXPECT_EQ(read(dir.file("other.html")), read(dir.file("square.html")));
}

TEST(ViewCli, WithoutATrajectoryThePageSaysSo) {
  Dir dir("notraj");
  ASSERT_EQ(kerf("plan " + sample("square.svg") + " --formats json -o " + dir.path.string()).status, 0);
  const auto v = kerf("view " + dir.file("square.plan.json"));
  ASSERT_EQ(v.status, 0) << v.out;
  EXPECT_NE(v.out.find("warning: no trajectory square.traj.csv"), std::string::npos) << v.out;
  EXPECT_NE(read(dir.file("square.html")).find("\"traj\":null"), std::string::npos);
}

TEST(ViewCli, BadInputIsOneMessageAndNoPage) {
  Dir dir("bad");
  std::ofstream(dir.file("x.plan.json")) << "{\"format\":\"kerf-plan\",\"version\":7}";
  const auto bad = kerf("view " + dir.file("x.plan.json"));
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("x.plan.json"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("version"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(dir.file("x.html")));

  ASSERT_EQ(kerf("plan " + sample("square.svg") + " --formats traj,json -o " + dir.path.string()).status, 0);
  std::ofstream(dir.file("run.csv")) << "t,x,y,theta,ul,ur,ul_cmd,ur_cmd,mode\n0,0,0,0,0,0,0,0,full\n0.01,1,zero,0,0,0,0,0,full\n";
  const auto run = kerf("view " + dir.file("square.plan.json") + " --run " + dir.file("run.csv"));
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_NE(run.out.find("run.csv"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("line 3"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir.file("square.html")));
  EXPECT_EQ(kerf("view " + dir.file("none.plan.json")).status, 2) << "a missing file is a usage error";
}

}  // namespace
