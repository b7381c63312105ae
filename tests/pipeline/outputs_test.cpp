// The outputs rendered and written side by side are the bytes rendered and written one
// after the other (pipeline.hpp, output_threads).
#include <gtest/gtest.h>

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

TEST(PipelineOutputs, AFailedWriteIsReportedAfterTheOthersAreWritten) {
  // The G-code's folder does not exist: its write fails, and the trajectory and plan.json,
  // written beside it at the same time, are whole.
  const Outputs some = parse_outputs("traj,gcode,json");
  const Result r = planned("keyhole.svg", some, 2);
  const test::TempDir dir("outputs-fail");
  std::filesystem::create_directory(dir / "plan.gcode");  // a folder where the file would go
  EXPECT_THROW(write_outputs(r, dir.file("plan"), some, 3), formats::WriteError);
  EXPECT_EQ(bytes_of(dir.file("plan.plan.json")), r.plan_json);
  EXPECT_FALSE(bytes_of(dir.file("plan.traj.csv")).empty());
}

}  // namespace
}  // namespace kerf::pipeline
