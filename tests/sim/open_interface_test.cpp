// The Open Interface parser on exact byte sequences, and the sensor stream's frames.
#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "sim/open_interface.hpp"
#include "sim/sensor_packets.hpp"

namespace kerf::sim {
namespace {

std::vector<Command> parse(const std::vector<std::uint8_t>& bytes, OiParser& p) {
  std::vector<Command> out;
  for (std::uint8_t b : bytes)
    if (auto c = p.feed(b)) out.push_back(*c);
  return out;
}

std::vector<Command> parse(const std::vector<std::uint8_t>& bytes) {
  OiParser p;
  return parse(bytes, p);
}

TEST(SimParser, DriveDirectRightThenLeftBigEndian) {
  // +100 = 0x0064 for the right wheel, -100 = 0xFF9C for the left.
  const auto c = parse({145, 0x00, 0x64, 0xFF, 0x9C});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CommandKind::DriveDirect);
  EXPECT_EQ(c[0].right, 100);
  EXPECT_EQ(c[0].left, -100);
}

TEST(SimParser, NegativeValues) {
  const auto c = parse({145, 0xFF, 0xFF, 0xFE, 0x0C});  // -1, -500
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].right, -1);
  EXPECT_EQ(c[0].left, -500);
}

TEST(SimParser, ClampsToFiveHundred) {
  const auto c = parse({145, 0x7F, 0xFF, 0x80, 0x00, 145, 0x01, 0xF5, 0xFE, 0x0B});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].raw_right, 32767);
  EXPECT_EQ(c[0].right, 500);
  EXPECT_EQ(c[0].raw_left, -32768);
  EXPECT_EQ(c[0].left, -500);
  EXPECT_EQ(c[1].right, 500);   // 501
  EXPECT_EQ(c[1].left, -500);   // -501
}

TEST(SimParser, CommandSplitAcrossReadsWaits) {
  OiParser p;
  EXPECT_TRUE(parse({128, 131, 145, 0x00}, p).size() == 2);
  EXPECT_TRUE(p.mid_command());
  EXPECT_TRUE(parse({0x32, 0x00}, p).empty());
  const auto c = parse({0x19}, p);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].right, 50);
  EXPECT_EQ(c[0].left, 25);
  EXPECT_FALSE(p.mid_command());
}

TEST(SimParser, UnknownOpcodeIsSkippedAlone) {
  const auto c = parse({99, 128, 0, 131});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].kind, CommandKind::Unknown);
  EXPECT_EQ(c[0].value, 99);
  EXPECT_EQ(c[1].kind, CommandKind::Start);
  EXPECT_EQ(c[2].kind, CommandKind::Unknown);
  EXPECT_EQ(c[3].kind, CommandKind::Safe);
}

TEST(SimParser, DriveConsumesItsFourBytes) {
  // Drive's data bytes look like Start: they must not be read as opcodes.
  const auto c = parse({137, 128, 128, 128, 128, 132});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, CommandKind::Drive);
  EXPECT_EQ(c[1].kind, CommandKind::Full);
}

TEST(SimParser, StreamSensorsPauseResume) {
  const auto c = parse({148, 2, 7, 14, 148, 0, 142, 7, 150, 0, 150, 1});
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].kind, CommandKind::Stream);
  EXPECT_EQ(c[0].ids, (std::vector<std::uint8_t>{7, 14}));
  EXPECT_EQ(c[1].kind, CommandKind::Stream);
  EXPECT_TRUE(c[1].ids.empty());
  EXPECT_EQ(c[2].kind, CommandKind::Sensors);
  EXPECT_EQ(c[2].ids, (std::vector<std::uint8_t>{7}));
  EXPECT_EQ(c[3].kind, CommandKind::PauseResume);
  EXPECT_EQ(c[3].value, 0);
  EXPECT_EQ(c[4].value, 1);
}

TEST(SimParser, StreamIdsMayLookLikeOpcodes) {
  const auto c = parse({148, 1, 128, 131});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].ids, (std::vector<std::uint8_t>{128}));
  EXPECT_EQ(c[1].kind, CommandKind::Safe);
}

unsigned byte_sum(const std::vector<std::uint8_t>& f) {
  return std::accumulate(f.begin(), f.end(), 0u);
}

TEST(SimPackets, StreamFrameLayoutAndChecksum) {
  SensorState s;
  s.bumps_drops = packet::kBumpLeft | packet::kBumpRight;
  s.overcurrents = packet::kOvercurrentLeft;
  const auto f = stream_frame({7, 14}, s);
  // 19 + 4 + 7 + 3 + 14 + 16 = 63: the checksum is 256 - 63.
  EXPECT_EQ(f, (std::vector<std::uint8_t>{19, 4, 7, 3, 14, 16, 193}));
  EXPECT_EQ(byte_sum(f) & 0xFF, 0u);
}

TEST(SimPackets, ChecksumZeroForEveryState) {
  for (int b = 0; b < 32; ++b)
    for (int o = 0; o < 32; ++o) {
      const SensorState s{static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(o)};
      const auto f = stream_frame({7, 14, 19, 6}, s);
      EXPECT_EQ(byte_sum(f) & 0xFF, 0u);
      EXPECT_EQ(f[1], f.size() - 3);  // n counts the bytes between itself and the checksum
    }
}

TEST(SimPackets, GroupsCarryPackets7And14) {
  const SensorState s{0x0C, 0x08};
  std::vector<std::uint8_t> g;
  append_packet(g, 6, s);
  ASSERT_EQ(g.size(), 52u);  // group 6: packets 7-42
  EXPECT_EQ(g[0], 0x0C);     // packet 7 first
  EXPECT_EQ(g[7], 0x08);     // packets 8-13 are 1 byte each
  std::vector<std::uint8_t> g1;
  append_packet(g1, 1, s);
  EXPECT_EQ(g1.size(), 10u);
  EXPECT_TRUE(packet_modelled(0));
  EXPECT_FALSE(packet_modelled(2));
  EXPECT_EQ(packet_length(19), 2);
  // Each group's length is the sum of its packets' (groups: 0 = 7-26, ..., 6 = 7-42).
  const std::pair<int, int> groups[] = {{7, 26}, {7, 16}, {17, 20}, {21, 26}, {27, 34}, {35, 42}, {7, 42}};
  for (int grp = 0; grp < 7; ++grp) {
    int sum = 0;
    for (int p = groups[grp].first; p <= groups[grp].second; ++p) sum += *packet_length(static_cast<std::uint8_t>(p));
    EXPECT_EQ(packet_length(static_cast<std::uint8_t>(grp)), sum) << grp;
  }
  EXPECT_FALSE(packet_length(43).has_value());
}

}  // namespace
}  // namespace kerf::sim
