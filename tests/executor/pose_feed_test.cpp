// Pose datagrams: parsing, quality, unwrapping and jumps; and one datagram over real UDP.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <numbers>
#include <string>

#include "executor/pose_feed.hpp"

using namespace kerf::executor;

TEST(RunPoseFeed, ParsesFourOrFiveFields) {
  const auto a = parse_pose_datagram("12.5 100 -20.25 1.5\n");
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->t, 12.5);
  EXPECT_DOUBLE_EQ(a->x, 100);
  EXPECT_DOUBLE_EQ(a->y, -20.25);
  EXPECT_DOUBLE_EQ(a->theta, 1.5);
  EXPECT_DOUBLE_EQ(a->quality, 1.0);
  const auto b = parse_pose_datagram("1 2 3 4 0.25");
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->quality, 0.25);
}

TEST(RunPoseFeed, RefusesMalformedLines) {
  for (const char* bad : {"", "1 2 3", "1 2 3 4 0.5 6", "1  2 3 4", "1 2 3 x", "1 2 3 4 1.5", "1 2 3 4 -0.1",
                          "1 2 3 nan", "1 2 3 4\n\n", " 1 2 3 4", "1,2,3,4", "1 2 3 4 "}) {
    EXPECT_FALSE(parse_pose_datagram(bad)) << "'" << bad << "'";
  }
}

TEST(RunPoseFeed, IgnoresLowQualityAndCountsBadLines) {
  ManualClock clock;
  PoseFeed feed(0, PoseSettings{}, clock);
  feed.accept("0 1 2 0.1 0.4");  // below min_quality 0.5
  feed.accept("garbage");
  feed.accept("0 1 2 0.1 0.6");
  const PoseSnapshot s = feed.snapshot(1.0);
  ASSERT_TRUE(s.latest);
  EXPECT_EQ(s.good, 1u);
  EXPECT_EQ(s.bad, 1u);
  EXPECT_EQ(s.low_quality, 1u);
  EXPECT_FALSE(s.jumped);
}

TEST(RunPoseFeed, UnwrapsHeadingAcrossPi) {
  ManualClock clock;
  PoseFeed feed(0, PoseSettings{}, clock);
  feed.accept("0 0 0 3.1");
  clock.advance(0.01);
  feed.accept("0.01 0 0 -3.1");  // 3.1 + 0.083: across the branch cut
  const PoseSnapshot s = feed.snapshot(1.0);
  ASSERT_TRUE(s.latest);
  EXPECT_NEAR(s.latest->theta, -3.1 + 2 * std::numbers::pi, 1e-12);
  EXPECT_FALSE(s.jumped);
}

TEST(RunPoseFeed, NoticesAJump) {
  ManualClock clock;
  PoseSettings settings;
  settings.jump_mm = 10;
  PoseFeed feed(0, settings, clock);
  feed.accept("0 0 0 0");
  feed.accept("0.01 5 0 0");
  EXPECT_FALSE(feed.snapshot(1.0).jumped);
  feed.accept("0.02 55 0 0");
  const PoseSnapshot s = feed.snapshot(1.0);
  EXPECT_TRUE(s.jumped);
  EXPECT_NE(s.jump_message.find("50.0 mm"), std::string::npos) << s.jump_message;
}

TEST(RunPoseFeed, ReceivesOverLoopbackUdp) {
  ScaledClock clock;
  PoseFeed feed(0, PoseSettings{}, clock);
  ASSERT_GT(feed.port(), 0);
  feed.start();
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<uint16_t>(feed.port()));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const std::string line = "3.5 10 20 0.5 0.9\n";
  bool seen = false;
  // Retry a few times: the receiver thread may not poll yet (no timing is asserted).
  for (int i = 0; i < 200 && !seen; ++i) {
    ::sendto(fd, line.data(), line.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    ::usleep(10000);
    seen = feed.snapshot(10.0).latest.has_value();
  }
  ::close(fd);
  feed.stop();
  ASSERT_TRUE(seen);
  const PoseSnapshot s = feed.snapshot(10.0);
  EXPECT_DOUBLE_EQ(s.latest->x, 10);
  EXPECT_DOUBLE_EQ(s.latest->y, 20);
}
