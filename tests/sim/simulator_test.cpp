// The simulator stepped by hand (no real time): link latency, modes, the stream's period
// and contents, the pose feed's latency, noise and faults, the truth rows.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "sim/simulator.hpp"

namespace kerf::sim {
namespace {

struct Recorder : SimOutputs {
  std::vector<std::vector<std::uint8_t>> serial_out;
  std::vector<double> serial_t;
  std::vector<std::string> poses;
  std::vector<double> truth_t;
  std::vector<Pose> truth_pose;
  const Simulator* sim = nullptr;
  void serial(std::span<const std::uint8_t> b) override {
    serial_out.emplace_back(b.begin(), b.end());
    serial_t.push_back(sim->now() + Simulator::kStep);  // the step being run
  }
  void pose(const std::string& line) override { poses.push_back(line); }
  void truth(double t, const Robot& r) override {
    truth_t.push_back(t);
    truth_pose.push_back(r.pose());
  }
};

struct Rig {
  explicit Rig(SimSetup setup = {}) : sim(setup, rec, log) { rec.sim = &sim; }
  void send(std::vector<std::uint8_t> bytes) { sim.receive(bytes); }
  std::ostringstream err;
  RateLog log{err};
  Recorder rec;
  Simulator sim;
};

const std::vector<std::uint8_t> kStartSafe = {128, 131};
std::vector<std::uint8_t> drive(int right, int left) {
  const auto hi = [](int v) { return static_cast<std::uint8_t>((v >> 8) & 0xFF); };
  const auto lo = [](int v) { return static_cast<std::uint8_t>(v & 0xFF); };
  return {145, hi(right), lo(right), hi(left), lo(left)};
}

TEST(SimCore, BytesActAfterTheLinkLatency) {
  Rig r;
  r.sim.advance_to(0.1);
  r.send(kStartSafe);
  r.send(drive(100, 100));
  const double latency = SimProfile{}.link_latency;
  r.sim.advance_to(0.1 + latency - 0.0015);
  EXPECT_EQ(r.sim.robot().mode(), OiMode::Off);
  r.sim.advance_to(0.1 + latency + 0.0015);
  EXPECT_EQ(r.sim.robot().mode(), OiMode::Safe);
  EXPECT_EQ(r.sim.robot().ur_cmd(), 100);
}

TEST(SimCore, PassiveAndOffIgnoreDrive) {
  Rig r;
  r.send(drive(100, 100));
  r.send({131});  // Safe before Start: ignored
  r.sim.advance_to(0.5);
  EXPECT_EQ(r.sim.robot().mode(), OiMode::Off);
  r.send({128});
  r.send(drive(100, 100));
  r.sim.advance_to(1.0);
  EXPECT_EQ(r.sim.robot().mode(), OiMode::Passive);
  EXPECT_EQ(r.sim.robot().ul_cmd(), 0);
  EXPECT_EQ(r.sim.robot().pose().x, 0.0);
  EXPECT_NE(r.err.str().find("ignored"), std::string::npos);
  r.send({131});
  r.send(drive(100, 100));
  r.sim.advance_to(2.0);
  EXPECT_GT(r.sim.robot().pose().x, 10.0);
}

TEST(SimCore, StreamEvery15MsWithValidFrames) {
  SimSetup setup;
  setup.faults = {parse_fault("wheel-stall@1:left")};
  Rig r(setup);
  r.send(kStartSafe);
  r.send({148, 2, 7, 14});
  r.send({145, 0, 50, 0, 50});  // driven: a held wheel draws its stall current
  r.sim.advance_to(2.0);
  ASSERT_GT(r.rec.serial_out.size(), 100u);
  for (std::size_t i = 1; i < r.rec.serial_t.size(); ++i)
    EXPECT_NEAR(r.rec.serial_t[i] - r.rec.serial_t[i - 1], 0.015, 1e-9);
  for (std::size_t i = 0; i < r.rec.serial_out.size(); ++i) {
    const auto& f = r.rec.serial_out[i];
    ASSERT_EQ(f.size(), 7u);
    EXPECT_EQ(std::accumulate(f.begin(), f.end(), 0u) & 0xFF, 0u);
    const bool stalled = r.rec.serial_t[i] > 1.0 + Simulator::kStep;
    EXPECT_EQ(f[5], stalled ? 0x10 : 0x00) << r.rec.serial_t[i];
  }
  r.send({150, 0});
  r.sim.advance_to(2.1);
  const std::size_t paused = r.rec.serial_out.size();
  r.sim.advance_to(3.0);
  EXPECT_EQ(r.rec.serial_out.size(), paused);
}

TEST(SimCore, SensorsAnswersOnce) {
  Rig r;
  r.send({128, 142, 7, 142, 99});
  r.sim.advance_to(0.1);
  ASSERT_EQ(r.rec.serial_out.size(), 1u);
  EXPECT_EQ(r.rec.serial_out[0], std::vector<std::uint8_t>{0});
}

TEST(SimCore, UnknownStreamPacketsAreDroppedWithAWarning) {
  Rig r;
  r.send({128, 148, 3, 200, 7, 22});
  r.sim.advance_to(0.1);
  ASSERT_FALSE(r.rec.serial_out.empty());
  // 19, n = 5 (7 + 1 byte, 22 + 2 bytes), 7, b, 22, 0, 0, checksum
  EXPECT_EQ(r.rec.serial_out[0].size(), 8u);
  EXPECT_NE(r.err.str().find("packet 200 unknown"), std::string::npos);
}

TEST(SimCore, SerialFreezeStopsTheStream) {
  SimSetup setup;
  setup.faults = {parse_fault("serial-freeze@1:0.5")};
  Rig r(setup);
  r.send({128, 148, 1, 7});
  r.sim.advance_to(2.0);
  for (double t : r.rec.serial_t) EXPECT_TRUE(t < 1.0 || t >= 1.5) << t;
  EXPECT_GT(r.rec.serial_t.back(), 1.5);
}

TEST(SimCore, TruthEvery10Ms) {
  Rig r;
  r.sim.advance_to(1.0);
  ASSERT_EQ(r.rec.truth_t.size(), 101u);
  for (std::size_t i = 0; i < r.rec.truth_t.size(); ++i)
    EXPECT_NEAR(r.rec.truth_t[i], 0.01 * static_cast<double>(i), 1e-12);
}

struct Line {
  double t, x, y, theta, q;
};
Line parse_line(const std::string& s) {
  Line l{};
  std::istringstream in(s);
  in >> l.t >> l.x >> l.y >> l.theta >> l.q;
  return l;
}

TEST(SimFeed, LatencyAndFaults) {
  SimSetup setup;
  setup.profile.pose_sigma_xy = 0;
  setup.profile.pose_sigma_theta = 0;
  setup.start = Pose{100, 50, 0.25};
  setup.faults = {parse_fault("pose-jump@1:40"), parse_fault("pose-stop@2")};
  Rig r(setup);
  r.send(kStartSafe);
  r.send(drive(100, 100));
  r.sim.advance_to(3.0);
  const double latency = setup.profile.pose_latency;
  ASSERT_FALSE(r.rec.poses.empty());
  EXPECT_NEAR(parse_line(r.rec.poses.front()).t, 0.0, 1e-9);  // published at t = latency
  const Line last = parse_line(r.rec.poses.back());
  EXPECT_LT(last.t + latency, 2.0);
  EXPECT_NEAR(last.t + latency, 1.99, 1e-9);
  EXPECT_EQ(r.rec.poses.size(), 198u);  // published at 0.02 ... 1.99 s, every 0.01
  // Each datagram carries the true pose of its stamp (truth rows come every 10 ms, as do
  // the stamps), x shifted by 40 mm if it was published from 1 s on.
  for (const std::string& s : r.rec.poses) {
    const Line l = parse_line(s);
    EXPECT_EQ(l.q, 1.0);
    const auto row = static_cast<std::size_t>(std::lround(l.t / 0.01));
    ASSERT_LT(row, r.rec.truth_pose.size());
    const Pose& truth = r.rec.truth_pose[row];
    const double shift = l.t + latency >= 1.0 - 1e-9 ? 40.0 : 0.0;
    EXPECT_NEAR(l.x, truth.x + shift, 5e-5) << s;  // 4 decimals
    EXPECT_NEAR(l.y, truth.y, 5e-5) << s;
    EXPECT_NEAR(l.theta, truth.theta, 5e-7) << s;
  }
  EXPECT_GT(r.rec.truth_pose.back().x, 250.0);  // it moved meanwhile
  EXPECT_NE(r.rec.poses.back().back(), ' ');
  EXPECT_EQ(r.rec.poses.back().back(), '\n');
}

TEST(SimFeed, SeedMakesNoiseReproducible) {
  SimSetup a;
  a.seed = 42;
  Rig r1(a), r2(a);
  SimSetup b;
  b.seed = 43;
  Rig r3(b);
  for (Rig* r : {&r1, &r2, &r3}) r->sim.advance_to(2.0);
  EXPECT_EQ(r1.rec.poses, r2.rec.poses);
  EXPECT_NE(r1.rec.poses, r3.rec.poses);
  // The noise has about the profile's sigma (1 mm): 199 samples put the estimate within 20 %.
  double sum2 = 0;
  for (const std::string& s : r1.rec.poses) sum2 += std::pow(parse_line(s).x, 2);
  const double sigma = std::sqrt(sum2 / static_cast<double>(r1.rec.poses.size()));
  EXPECT_NEAR(sigma, a.profile.pose_sigma_xy, 0.2 * a.profile.pose_sigma_xy);
}

}  // namespace
}  // namespace kerf::sim
