// The real kerf-sim on loopback: a pseudo-terminal, the pose feed on a free UDP port, the
// truth log and the serial capture; then one test per fault. Runs at --time-scale so that
// seconds of the robot's clock take a fraction of a second. Assertions are on what the
// program wrote and sent, never on how long anything took.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "sim/sim_profile.hpp"
#include "tests/sim/sim_process.hpp"
#include "tests/support/tolerances.hpp"

namespace kerf::test {
namespace {

constexpr const char* kScale = "5";  // 1 s of the robot's clock in 0.2 s
const sim::SimProfile kProfile;      // the defaults the program runs with

double target(const sim::MotorProfile& m, int command) { return m.gain * command + m.offset; }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct SimRun {
  explicit SimRun(const std::string& name, std::vector<std::string> extra = {})
      : dir(temp_folder(name)), truth(dir + "/truth.csv") {
    std::vector<std::string> args{"--pose-port", std::to_string(poses.port()), "--truth", truth,
                                  "--serial-capture", dir + "/capture.bin", "--time-scale", kScale,
                                  "--seed", "7"};
    args.insert(args.end(), extra.begin(), extra.end());
    sim = std::make_unique<SimProcess>(args, dir + "/stderr.txt");
    pty = sim->open_pty();
  }
  ~SimRun() { std::filesystem::remove_all(dir); }
  PoseListener poses;
  std::string dir, truth, pty;
  std::unique_ptr<SimProcess> sim;
};

// Frames' value of packet `id` in order (frames without it are skipped).
std::vector<int> packet_values(const std::vector<Frame>& frames, std::uint8_t id) {
  std::vector<int> v;
  for (const Frame& f : frames)
    for (const auto& [pid, data] : f.packets)
      if (pid == id) v.push_back(data.at(0));
  return v;
}

TEST(SimProcess, DrivesAsCommandedStreamsAndStops) {
  SimRun run("drive", {"--start", "100,200,0.5", "--profile",
                    KERF_SOURCE_DIR "/samples/create-sim.toml"});
  SimProcess& s = *run.sim;
  s.send({128, 131});
  s.send(drive_direct(100, 100));
  s.send({148, 2, 7, 14});
  s.collect_until_stamp(2.0, run.poses);
  s.send(drive_direct(0, 0));
  s.collect_until_stamp(3.0, run.poses);
  s.close_pty();
  EXPECT_EQ(s.wait(), 0);

  // The pose feed: 5 fields, quality 1, 10 ms apart, near the start pose at first.
  ASSERT_GT(s.datagrams().size(), 100u);
  const Pose5 first = SimProcess::parse(s.datagrams().front());
  EXPECT_NEAR(first.x, 100, 5 * kProfile.pose_sigma_xy);
  EXPECT_NEAR(first.y, 200, 5 * kProfile.pose_sigma_xy);
  EXPECT_NEAR(first.theta, 0.5, 5 * kProfile.pose_sigma_theta);
  for (std::size_t i = 0; i < s.datagrams().size(); ++i) {
    const Pose5 p = SimProcess::parse(s.datagrams()[i]);
    EXPECT_EQ(p.quality, 1.0);
    EXPECT_EQ(s.datagrams()[i].back(), '\n');
    if (i > 0) {
      EXPECT_NEAR(p.t - SimProcess::parse(s.datagrams()[i - 1]).t, 0.01, 1e-6);
    }
  }

  // The stream: whole frames only, packets 7 and 14, all clear.
  std::size_t bad = 0;
  const auto frames = split_frames(s.received(), bad);
  EXPECT_EQ(bad, 0u);
  ASSERT_GT(frames.size(), 20u);
  for (const Frame& f : frames) {
    ASSERT_EQ(f.packets.size(), 2u);
    EXPECT_EQ(f.packets[0].first, 7);
    EXPECT_EQ(f.packets[1].first, 14);
    EXPECT_EQ(f.packets[0].second[0], 0);
    EXPECT_EQ(f.packets[1].second[0], 0);
  }

  // The capture holds exactly the bytes sent.
  const std::string capture = read_file(run.dir + "/capture.bin");
  EXPECT_EQ(std::vector<std::uint8_t>(capture.begin(), capture.end()), s.sent());

  // The truth log: the comments and header, rows every 10 ms, the wheels at
  // gain * 100 + offset while commanded 100, then at rest with the pose still.
  const TruthLog log = read_truth(run.truth);
  EXPECT_EQ(log.comments.front(), "kerf-sim-truth 1");
  EXPECT_EQ(log.header, "t,x,y,theta,ul,ur,ul_cmd,ur_cmd,mode");
  ASSERT_GT(log.rows.size(), 200u);
  EXPECT_EQ(log.rows.front().x, 100.0);
  for (std::size_t i = 1; i < log.rows.size(); ++i)
    ASSERT_NEAR(log.rows[i].t - log.rows[i - 1].t, 0.01, 1e-6);
  double since_100 = -1;
  int steady = 0;
  for (const TruthRow& r : log.rows) {
    if (r.ul_cmd != 100) continue;
    EXPECT_EQ(r.ur_cmd, 100);
    EXPECT_EQ(r.mode, "safe");
    if (since_100 < 0) since_100 = r.t;
    if (r.t - since_100 < 20 * kProfile.left.tau) continue;  // the lag has settled
    ++steady;
    EXPECT_NEAR(r.ul, target(kProfile.left, 100), kSimTruthSpeedMmS);
    EXPECT_NEAR(r.ur, target(kProfile.right, 100), kSimTruthSpeedMmS);
  }
  EXPECT_GT(steady, 50);
  const TruthRow& last = log.rows.back();
  EXPECT_EQ(last.ul_cmd, 0);
  EXPECT_LT(std::abs(last.ul) + std::abs(last.ur), 0.01);
  EXPECT_LT(last.theta, 0.5);  // the left wheel is faster: it turned right
  EXPECT_GT(std::hypot(last.x - 100, last.y - 200), 100.0);
  const TruthRow& before = log.rows[log.rows.size() - 11];
  EXPECT_NEAR(last.x, before.x, 0.01);
}

TEST(SimProcess, LinkIsMadeAndRemoved) {
  const std::string dir = temp_folder("link");
  const std::string link = dir + "/robot";
  std::filesystem::create_symlink("/nonexistent/stale", link);  // from an old run
  {
    PoseListener poses;
    SimProcess s({"--link", link, "--pose-port", std::to_string(poses.port())});
    const std::string pty = s.open_pty();
    EXPECT_EQ(std::filesystem::read_symlink(link).string(), pty);
    s.send({128});
    s.collect(0.05, nullptr);
    s.close_pty();
    EXPECT_EQ(s.wait(), 0);
  }
  EXPECT_FALSE(std::filesystem::is_symlink(link));
  std::ofstream(link) << "not a link";
  PoseListener poses;
  SimProcess refused({"--link", link, "--pose-port", std::to_string(poses.port())}, dir + "/err.txt");
  EXPECT_EQ(refused.first_line(), "");
  EXPECT_EQ(refused.wait(), 1);
  EXPECT_NE(read_file(dir + "/err.txt").find("not a symbolic link"), std::string::npos);
  EXPECT_EQ(read_file(link), "not a link");
  std::filesystem::remove_all(dir);
}

TEST(SimProcess, BadUsageIsStatusTwo) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--fault", "pose-stop@x"}, {"--start", "1,2"}, {"--time-scale", "0"},
        {"--no-such-option"}}) {
    SimProcess s(args, "/dev/null");
    EXPECT_EQ(s.first_line(), "");
    EXPECT_EQ(s.wait(), 2) << args[0];
  }
}

TEST(SimProcess, SigtermEndsCleanlyWithAWholeLog) {
  SimRun run("sigterm");
  run.sim->collect_until_stamp(1.0, run.poses);
  run.sim->signal(SIGTERM);
  EXPECT_EQ(run.sim->wait(), 0);
  const std::string text = read_file(run.truth);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_GE(read_truth(run.truth).rows.back().t, 1.0);
}

TEST(SimFault, PoseStop) {
  SimRun run("pose-stop", {"--fault", "pose-stop@1.5"});
  SimProcess& s = *run.sim;
  s.send({128});
  s.collect_until_stamp(1.0, run.poses);
  s.collect(0.6, &run.poses);  // 3 s of the robot's clock
  s.close_pty();
  EXPECT_EQ(s.wait(), 0);
  ASSERT_FALSE(s.datagrams().empty());
  const double last = s.parsed_last().t;
  EXPECT_LT(last + kProfile.pose_latency, 1.5);
  EXPECT_GE(last + kProfile.pose_latency, 1.5 - 0.0105);  // the feed ran up to the fault
  EXPECT_GT(read_truth(run.truth).rows.back().t, 2.5);   // and the robot after it
}

TEST(SimFault, PoseJump) {
  SimRun run("pose-jump", {"--fault", "pose-jump@1.5:40"});
  SimProcess& s = *run.sim;
  s.collect_until_stamp(2.5, run.poses);
  s.signal(SIGTERM);
  EXPECT_EQ(s.wait(), 0);
  // The robot stands at the origin: x is noise before, noise + 40 mm after the jump.
  double before = 0, after = 0;
  int nb = 0, na = 0;
  for (const std::string& d : s.datagrams()) {
    const Pose5 p = SimProcess::parse(d);
    const bool jumped = p.t + kProfile.pose_latency >= 1.5 - 1e-6;
    (jumped ? after : before) += p.x;
    ++(jumped ? na : nb);
  }
  ASSERT_GT(nb, 50);
  ASSERT_GT(na, 50);
  // Means of n samples of sigma 1 mm: 6 / sqrt(n) is far beyond chance.
  EXPECT_NEAR(before / nb, 0.0, 6 * kProfile.pose_sigma_xy / std::sqrt(nb));
  EXPECT_NEAR(after / na, 40.0, 6 * kProfile.pose_sigma_xy / std::sqrt(na));
}

TEST(SimFault, WheelStall) {
  SimRun run("wheel-stall", {"--fault", "wheel-stall@1.5:right"});
  SimProcess& s = *run.sim;
  s.send({128, 132, 148, 1, 14});
  s.send(drive_direct(100, 100));
  s.collect_until_stamp(0.2, run.poses);
  const double sent_by = s.parsed_last().t + kProfile.pose_latency;
  s.collect_until_stamp(2.5, run.poses);
  s.close_pty();
  EXPECT_EQ(s.wait(), 0);
  ASSERT_LT(sent_by, 1.5) << "the machine is too slow for this test's margin";
  std::size_t bad = 0;
  const std::vector<int> oc = packet_values(split_frames(s.received(), bad), 14);
  ASSERT_FALSE(oc.empty());
  EXPECT_EQ(oc.front(), 0);
  EXPECT_EQ(oc.back(), 0x08);  // bit 3: right wheel
  for (std::size_t i = 1; i < oc.size(); ++i) EXPECT_TRUE(oc[i] == oc[i - 1] || oc[i] == 0x08);
  for (const TruthRow& r : read_truth(run.truth).rows) {
    if (r.t > 1.5) {
      EXPECT_EQ(r.ur, 0.0) << r.t;
      EXPECT_GT(r.ul, 50.0) << r.t;
    } else if (r.t > 1.0) {
      EXPECT_GT(r.ur, 50.0) << r.t;
    }
  }
}

TEST(SimFault, SerialFreezeHoldsBytesUntilTheThaw) {
  SimRun run("freeze", {"--fault", "serial-freeze@0:2"});
  SimProcess& s = *run.sim;
  s.collect_until_stamp(0.0, run.poses);
  s.send({128, 131, 148, 1, 7});
  s.send(drive_direct(100, 100));
  const double sent_by = s.parsed_last().t + kProfile.pose_latency + 0.01;
  s.collect_until_stamp(3.0, run.poses);
  s.close_pty();
  EXPECT_EQ(s.wait(), 0);
  ASSERT_LT(sent_by, 2.0) << "the machine is too slow for this test's margin";
  std::size_t bad = 0;
  EXPECT_FALSE(split_frames(s.received(), bad).empty());  // the stream starts after the thaw
  double first_safe = -1;
  for (const TruthRow& r : read_truth(run.truth).rows) {
    if (r.mode == "off") continue;
    first_safe = r.t;
    break;
  }
  EXPECT_GE(first_safe, 2.0);
  EXPECT_LE(first_safe, 2.0 + kProfile.link_latency + 0.02);
}

TEST(SimFault, SerialFreezeForEverKeepsTheLastCommand) {
  SimRun run("freeze-ever", {"--fault", "serial-freeze@1.5"});
  SimProcess& s = *run.sim;
  s.send({128, 131});
  s.send(drive_direct(100, 100));
  s.collect_until_stamp(0.2, run.poses);
  const double sent_by = s.parsed_last().t + kProfile.pose_latency;
  s.collect_until_stamp(2.0, run.poses);
  s.send(drive_direct(0, 0));  // never heard
  s.collect_until_stamp(3.0, run.poses);
  s.signal(SIGTERM);
  EXPECT_EQ(s.wait(), 0);
  ASSERT_LT(sent_by, 1.5) << "the machine is too slow for this test's margin";
  const TruthLog log = read_truth(run.truth);
  EXPECT_GT(log.rows.back().t, 2.9);
  EXPECT_EQ(log.rows.back().ul_cmd, 100);
  EXPECT_GT(log.rows.back().ul, 50.0);
}

TEST(SimFault, BumpSetsPacket7) {
  SimRun run("bump", {"--fault", "bump@1.5"});
  SimProcess& s = *run.sim;
  s.send({128, 131, 148, 1, 7});
  s.collect_until_stamp(2.5, run.poses);
  s.close_pty();
  EXPECT_EQ(s.wait(), 0);
  std::size_t bad = 0;
  const std::vector<int> v = packet_values(split_frames(s.received(), bad), 7);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.front(), 0);
  EXPECT_EQ(v.back(), 0x03);  // both bumpers
  EXPECT_EQ(read_truth(run.truth).rows.back().mode, "safe");  // a bump does not stop a Create
}

TEST(SimFault, WheelDropInSafeGoesPassive) {
  SimRun run("wheel-drop", {"--fault", "wheel-drop@1.5"});
  SimProcess& s = *run.sim;
  s.send({128, 131, 148, 1, 7});
  s.send(drive_direct(100, 100));
  s.collect_until_stamp(2.5, run.poses);
  s.close_pty();
  EXPECT_EQ(s.wait(), 0);
  std::size_t bad = 0;
  const std::vector<int> v = packet_values(split_frames(s.received(), bad), 7);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.back(), 0x0C);  // both wheel drops
  for (const TruthRow& r : read_truth(run.truth).rows) {
    if (r.t > 1.0 && r.t < 1.5) {
      EXPECT_EQ(r.mode, "safe");
      EXPECT_GT(r.ul, 50.0);
    }
    if (r.t > 1.5) {
      EXPECT_EQ(r.mode, "passive");
      EXPECT_EQ(r.ul_cmd, 0);
    }
    if (r.t > 2.0) {
      EXPECT_LT(std::abs(r.ul), 0.01);
    }
  }
}

}  // namespace
}  // namespace kerf::test
