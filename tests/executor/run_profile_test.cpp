// The executor's tables of the robot profile: defaults, the sample, and strict errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "executor/run_profile.hpp"
#include "formats/input_error.hpp"

using namespace kerf::executor;

namespace {

std::string write_profile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("kerf_run_profile_" + name + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

// The error's text for a profile, or "" if it reads.
std::string error_for(const std::string& name, const std::string& text) {
  try {
    read_run_profile(write_profile(name, text));
  } catch (const kerf::formats::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RunProfile, DefaultsAreThePapersRobot) {
  const RunProfile p = default_run_profile();
  EXPECT_EQ(p.link.baud, 57600);
  EXPECT_EQ(p.link.mode, OiMode::Safe);
  EXPECT_EQ(p.pose.port, 5600);
  EXPECT_DOUBLE_EQ(p.control.abort_cross_track, 15.0);
  EXPECT_DOUBLE_EQ(p.control.calibration.left_gain, 0.855);
  EXPECT_DOUBLE_EQ(p.control.calibration.right_offset, -0.611);
  EXPECT_DOUBLE_EQ(p.robot.wheel_base, 258.0);
}

TEST(RunProfile, ReadsTheSample) {
  const RunProfile p = read_run_profile(KERF_SOURCE_DIR "/samples/create.toml");
  EXPECT_EQ(p.robot.name, "create");
  EXPECT_EQ(p.link.baud, 57600);
  EXPECT_TRUE(p.link.sensors);
  EXPECT_DOUBLE_EQ(p.control.step, 0.05);
  EXPECT_DOUBLE_EQ(p.control.calibration.right_gain, 0.7337);
}

TEST(RunProfile, ReadsEveryTable) {
  const RunProfile p = read_run_profile(write_profile("all", R"([robot]
wheel_base = 235.0
[link]
baud = 115200
mode = "full"
sensors = false
[pose]
port = 6000
stale_after = 0.3
[control]
horizon = 10
abort_cross_track = 8
[control.calibration]
left_gain = 1.0
adapt = false
)"));
  EXPECT_DOUBLE_EQ(p.robot.wheel_base, 235.0);
  EXPECT_EQ(p.link.baud, 115200);
  EXPECT_EQ(p.link.mode, OiMode::Full);
  EXPECT_FALSE(p.link.sensors);
  EXPECT_EQ(p.pose.port, 6000);
  EXPECT_DOUBLE_EQ(p.pose.stale_after, 0.3);
  EXPECT_EQ(p.control.horizon, 10);
  EXPECT_DOUBLE_EQ(p.control.abort_cross_track, 8.0);
  EXPECT_DOUBLE_EQ(p.control.calibration.left_gain, 1.0);
  EXPECT_FALSE(p.control.calibration.adapt);
}

TEST(RunProfile, UnknownKeyNamesItsLineAndKey) {
  const std::string e = error_for("unknown", "[robot]\n[link]\nbaud = 57600\nbuad = 9600\n");
  EXPECT_NE(e.find("line 4"), std::string::npos) << e;
  EXPECT_NE(e.find("buad"), std::string::npos) << e;
  EXPECT_NE(e.find("kerf_run_profile_unknown.toml"), std::string::npos) << e;
}

TEST(RunProfile, RefusesBadValues) {
  EXPECT_NE(error_for("mode", "[robot]\n[link]\nmode = \"passive\"\n").find("link.mode"), std::string::npos);
  EXPECT_NE(error_for("baud", "[robot]\n[link]\nbaud = 12345\n").find("baud"), std::string::npos);
  EXPECT_NE(error_for("port", "[robot]\n[pose]\nport = 70000\n").find("pose.port"), std::string::npos);
  EXPECT_NE(error_for("step", "[robot]\n[control]\nstep = -1\n").find("control.step"), std::string::npos);
  EXPECT_NE(error_for("gain", "[robot]\n[control.calibration]\nleft_gain = 0\n").find("left_gain"), std::string::npos);
  EXPECT_NE(error_for("flag", "[robot]\n[link]\nsensors = 1\n").find("sensors"), std::string::npos);
  EXPECT_NE(error_for("table", "[robot]\n[controls]\n").find("controls"), std::string::npos);
  EXPECT_NE(error_for("lag", "[robot]\n[control]\nlag_full_rate = 5\nlag_zero_rate = 4\n").find("lag_zero_rate"), std::string::npos);
  EXPECT_NE(error_for("syntax", "[robot]\n[link\n").find("line 2"), std::string::npos);
  EXPECT_EQ(error_for("ok", "[robot]\n[link]\nbaud = 9600\n"), "");
}

// describe() lists every key the reader takes, with its value: its lines for [link], [pose],
// [control] and [control.calibration], written back as a profile, read to the same lines.
TEST(RunProfile, DescribeListsEveryKeySoItReadsBack) {
  const RunProfile p = read_run_profile(write_profile("described", R"([robot]
[link]
mode = "full"
startup_grace = 1.25
[control]
resume_distance = 7.5
resume_heading = 0.3
[control.calibration]
dead_band = 12
)"));
  const std::vector<std::string> lines = describe(p);
  std::map<std::string, std::string> tables;  // "control.calibration" -> its "key = value" lines
  for (const std::string& l : lines) {
    const size_t space = l.find(' '), dot = l.rfind('.', space);
    const std::string table = l.substr(0, dot), key = l.substr(dot + 1, space - dot - 1);
    std::string value = l.substr(space + 1);
    if (table.rfind("robot", 0) == 0 || table == "profile" || dot == std::string::npos) continue;
    if (value.find_first_not_of("0123456789.-+e") != std::string::npos && value != "true" && value != "false")
      value = '"' + value + '"';
    tables[table] += key + " = " + value + "\n";
  }
  ASSERT_EQ(tables.size(), 4u);
  EXPECT_NE(tables["link"].find("startup_grace = 1.25"), std::string::npos) << tables["link"];
  EXPECT_NE(tables["control"].find("resume_distance = 7.5"), std::string::npos) << tables["control"];
  EXPECT_NE(tables["control"].find("resume_heading = 0.3"), std::string::npos) << tables["control"];
  std::string text = "[robot]\n";
  for (const auto& [table, keys] : tables) text += "[" + table + "]\n" + keys;
  const RunProfile back = read_run_profile(write_profile("described_back", text));
  std::vector<std::string> again = describe(back);
  ASSERT_EQ(again.size(), lines.size()) << text;
  for (size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(again[i], lines[i]);  // [0] names the file
}
