// The outputs rendered and written side by side are the bytes rendered and written one
// after the other (pipeline.hpp, output_threads).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "pipeline/pipeline.hpp"
#include "tests/support/temp_dir.hpp"

namespace kerf::pipeline {
namespace {

// A file's bytes without the PDF's creation date, the one field that differs from run to
// run. (The SVG's surface ids, which Cairo counts over every surface the process has made on
// any thread, are numbered again by the exporter: "four" runs after "one" and must still
// give the same bytes.)
std::string normalised(const std::string& report) {
  static const std::regex date(R"(/CreationDate \(D:[0-9]+Z?\))");
  return std::regex_replace(report, date, "/CreationDate ()");
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Result planned(const std::string& sample, const Outputs& outputs, unsigned threads) {
  Settings s;
  s.output_threads = threads;
  return run("samples/" + sample, s, outputs);  // tests run in the source tree
}

TEST(PipelineOutputs, SideBySideTheyAreTheBytesOfOneAfterTheOther) {
  const Outputs all = parse_outputs("traj,gcode,json,svg,pdf,png,html");
  for (const char* sample : {"keyhole.svg", "plate_holes.dxf"}) {
    SCOPED_TRACE(sample);
    const Result one = planned(sample, all, 1), four = planned(sample, all, 4);
    EXPECT_FALSE(one.plan_json.empty());
    EXPECT_EQ(one.plan_json, four.plan_json);
    EXPECT_EQ(one.gcode, four.gcode);
    EXPECT_EQ(one.viewer, four.viewer);
    ASSERT_EQ(one.reports.size(), 3u);
    ASSERT_EQ(four.reports.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(one.reports[i].first, four.reports[i].first);
      EXPECT_FALSE(one.reports[i].second.empty());
      EXPECT_EQ(normalised(one.reports[i].second), normalised(four.reports[i].second)) << "report " << i;
    }

    const test::TempDir a("outputs-one"), b("outputs-four");
    write_outputs(one, a.file("plan"), all, 1);
    write_outputs(four, b.file("plan"), all, 4);
    for (Output o : kAllOutputs) {
      const std::string name = std::string("plan.") + extension(o);
      const std::string x = bytes_of(a.file(name)), y = bytes_of(b.file(name));
      EXPECT_FALSE(x.empty()) << name;
      EXPECT_EQ(normalised(x), normalised(y)) << name;
    }
  }
}

TEST(PipelineOutputs, AFailedFileLeavesEveryTargetAsItWas) {
  // The G-code's target is a folder, so its rename fails after every file is whole; the
  // trajectory is put in place before it (the order of kAllOutputs), plan.json is not, and
  // no temporary is left. (A file that fails before the renames leaves every target as it
  // was: PendingFile's tests in tests/bad/atomic_file_test.cpp.)
  const Outputs some = parse_outputs("traj,gcode,json");
  const Result r = planned("keyhole.svg", some, 2);
  const test::TempDir dir("outputs-fail");
  std::filesystem::create_directory(dir / "plan.gcode");
  EXPECT_THROW(write_outputs(r, dir.file("plan"), some, 3), formats::WriteError);
  EXPECT_FALSE(bytes_of(dir.file("plan.traj.csv")).empty());
  EXPECT_FALSE(std::filesystem::exists(dir / "plan.plan.json"));

  size_t left = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    if (e.path().filename().string().starts_with(".")) ++left;
  EXPECT_EQ(left, 0u) << "a temporary file was left";
}

TEST(PipelineOutputs, RunAndWriteWritesWhatRunRendersAndWriteOutputsWrites) {
  const Outputs all = parse_outputs("traj,gcode,json,svg,pdf,png,html");
  const test::TempDir a("run-then-write"), b("run-and-write");
  Settings s;
  s.output_threads = 3;
  write_outputs(run("samples/keyhole.svg", s, all), a.file("plan"), all, 3);
  const Result r = run_and_write("samples/keyhole.svg", s, all, b.file("plan"));
  EXPECT_FALSE(r.plan_json.empty());
  for (Output o : kAllOutputs) {
    const std::string name = std::string("plan.") + extension(o);
    EXPECT_EQ(normalised(bytes_of(a.file(name))), normalised(bytes_of(b.file(name)))) << name;
  }
}

}  // namespace
}  // namespace kerf::pipeline
