// Fault specs (strict parsing, the schedule) and the simulator profile (TOML, strict keys).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "formats/input_error.hpp"
#include "sim/cli_values.hpp"
#include "sim/faults.hpp"
#include "sim/sim_profile.hpp"

namespace kerf::sim {
namespace {

TEST(SimFaults, ParsesEveryKind) {
  const Fault stop = parse_fault("pose-stop@12.5");
  EXPECT_EQ(stop.kind, FaultKind::PoseStop);
  EXPECT_DOUBLE_EQ(stop.at, 12.5);
  EXPECT_DOUBLE_EQ(parse_fault("pose-jump@1").jump_mm, 50.0);
  EXPECT_DOUBLE_EQ(parse_fault("pose-jump@1:-30").jump_mm, -30.0);
  EXPECT_EQ(parse_fault("wheel-stall@2").side, Side::Left);
  EXPECT_EQ(parse_fault("wheel-stall@2:right").side, Side::Right);
  EXPECT_TRUE(std::isinf(parse_fault("serial-freeze@3").duration));
  EXPECT_DOUBLE_EQ(parse_fault("serial-freeze@3:1.5").duration, 1.5);
  EXPECT_EQ(parse_fault("bump@0").side, Side::Both);
  EXPECT_EQ(parse_fault("wheel-drop@0:left").side, Side::Left);
}

TEST(SimFaults, RefusesMalformedSpecs) {
  for (const char* bad : {"pose-stop", "pose-stop@", "pose-stop@-1", "pose-stop@1:x", "pose-stop@1s",
                          "pose-jump@1:abc", "pose-jump@1:", "wheel-stall@2:both", "serial-freeze@1:0",
                          "serial-freeze@1:-2", "foo@1", "bump@1:middle", "pose-jump@1e999", "@1"})
    EXPECT_THROW(parse_fault(bad), FaultSpecError) << bad;
}

TEST(SimFaults, ScheduleAnswersByTime) {
  const FaultSchedule s({parse_fault("pose-jump@1:10"), parse_fault("pose-jump@2:5"),
                         parse_fault("serial-freeze@1:1"), parse_fault("serial-freeze@1.5:2"),
                         parse_fault("wheel-stall@3:right"), parse_fault("bump@4"),
                         parse_fault("wheel-drop@5:right"), parse_fault("pose-stop@6")});
  EXPECT_EQ(s.pose_shift_x(0.5), 0.0);
  EXPECT_EQ(s.pose_shift_x(1.0), 10.0);
  EXPECT_EQ(s.pose_shift_x(2.5), 15.0);
  EXPECT_FALSE(s.serial_frozen(0.99));
  EXPECT_TRUE(s.serial_frozen(1.0));
  EXPECT_TRUE(s.serial_frozen(3.4));
  EXPECT_FALSE(s.serial_frozen(3.5));
  EXPECT_DOUBLE_EQ(s.serial_thaw(1.2), 3.5);  // the second freeze starts inside the first
  EXPECT_FALSE(s.hazards(2.9).stall_right);
  EXPECT_TRUE(s.hazards(3).stall_right);
  EXPECT_FALSE(s.hazards(3).stall_left);
  EXPECT_EQ(s.hazards(4).bumps, 0x03);
  EXPECT_EQ(s.hazards(5).drops, 0x04);
  EXPECT_FALSE(s.pose_stopped(5.9));
  EXPECT_TRUE(s.pose_stopped(6));
}

TEST(SimStart, ParsesThreeNumbers) {
  const Pose p = parse_start("100,-20.5,1.5707963");
  EXPECT_DOUBLE_EQ(p.x, 100);
  EXPECT_DOUBLE_EQ(p.y, -20.5);
  EXPECT_DOUBLE_EQ(p.theta, 1.5707963);
  for (const char* bad : {"", "1,2", "1,2,3,4", "1,,3", "a,2,3", "1,2,nan", "1 ,2,3"})
    EXPECT_THROW(parse_start(bad), UsageError) << bad;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("kerf-sim-" + name + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

TEST(SimProfile, SampleIsTheBuiltInDefault) {
  const SimProfile s = read_sim_profile(KERF_SOURCE_DIR "/samples/create-sim.toml");
  const SimProfile d;
  EXPECT_EQ(s.name, d.name);
  EXPECT_EQ(s.wheel_base, d.wheel_base);
  for (auto [a, b] : {std::pair{s.left, d.left}, std::pair{s.right, d.right}}) {
    EXPECT_EQ(a.gain, b.gain);
    EXPECT_EQ(a.offset, b.offset);
    EXPECT_EQ(a.dead_band, b.dead_band);
    EXPECT_EQ(a.saturation, b.saturation);
    EXPECT_EQ(a.tau, b.tau);
    EXPECT_EQ(a.reversal_dwell.slow, b.reversal_dwell.slow);
    EXPECT_EQ(a.reversal_dwell.slow_below, b.reversal_dwell.slow_below);
    EXPECT_EQ(a.reversal_dwell.intercept, b.reversal_dwell.intercept);
    EXPECT_EQ(a.reversal_dwell.slope, b.reversal_dwell.slope);
  }
  EXPECT_EQ(s.link_latency, d.link_latency);
  EXPECT_EQ(s.pose_latency, d.pose_latency);
  EXPECT_EQ(s.pose_sigma_xy, d.pose_sigma_xy);
  EXPECT_EQ(s.pose_sigma_theta, d.pose_sigma_theta);
  EXPECT_EQ(s.pose_rate, d.pose_rate);
  EXPECT_EQ(d.left.gain, 0.855);  // the paper authors' fit
  EXPECT_EQ(d.right.offset, -0.611);
}

TEST(SimProfile, ReadsOverrides) {
  const SimProfile p = read_sim_profile(write_temp(
      "overrides", "[sim]\nwheel_base = 235\n[sim.motor]\ntau = 0\ndead_band = 2\n[sim.right]\ngain = 1\n"
                   "[sim.pose]\nsigma_xy = 0\nrate = 50\n"));
  EXPECT_EQ(p.wheel_base, 235);
  EXPECT_EQ(p.left.tau, 0);
  EXPECT_EQ(p.right.dead_band, 2);
  EXPECT_EQ(p.right.gain, 1);
  EXPECT_EQ(p.left.gain, 0.855);
  EXPECT_EQ(p.pose_sigma_xy, 0);
  EXPECT_EQ(p.pose_rate, 50);
}

void expect_refused(const std::string& name, const std::string& text, const std::string& where,
                    const std::string& reason_part) {
  const std::string path = write_temp(name, text);
  try {
    read_sim_profile(path);
    ADD_FAILURE() << name << ": accepted";
  } catch (const formats::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.where(), where) << name;
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
  }
}

TEST(SimProfile, RefusesBadFiles) {
  expect_refused("unknown", "[sim]\nwheel_bse = 3\n", "line 2", "unknown key wheel_bse in [sim]");
  expect_refused("unknown-pose", "[sim]\n[sim.pose]\nlatncy = 3\n", "line 3", "in [sim.pose]");
  expect_refused("negative-tau", "[sim]\n[sim.motor]\ntau = -1\n", "line 3 (tau)", ">= 0");
  expect_refused("text", "[sim]\nwheel_base = \"wide\"\n", "line 2 (wheel_base)", "number");
  expect_refused("not-table", "[sim]\nmotor = 3\n", "line 2 (motor)", "table");
  expect_refused("no-sim", "[robot]\n", "", "no [sim] table");
  expect_refused("fast-feed", "[sim]\n[sim.pose]\nrate = 2000\n", "line 3 (rate)", "1000");
  expect_refused("syntax", "[sim\n", "line 1", "");
}

}  // namespace
}  // namespace kerf::sim
