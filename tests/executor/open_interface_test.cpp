// Open Interface bytes: Drive Direct encoding and the sensor stream decoder.
#include <gtest/gtest.h>

#include <vector>

#include "executor/open_interface.hpp"
#include "tests/executor/stream_frame.hpp"

namespace oi = kerf::executor::oi;

TEST(RunOpenInterface, DriveDirectIsRightThenLeftBigEndian) {
  // Right 200 = 0x00C8, left -200 = 0xFF38 (two's complement).
  const auto b = oi::drive_direct(-200, 200);
  EXPECT_EQ(b[0], 0x91);
  EXPECT_EQ(b[1], 0x00);
  EXPECT_EQ(b[2], 0xC8);
  EXPECT_EQ(b[3], 0xFF);
  EXPECT_EQ(b[4], 0x38);
}

TEST(RunOpenInterface, DriveDirectSmallValuesAndZero) {
  const auto z = oi::drive_direct(0, 0);
  EXPECT_EQ(z, (std::array<uint8_t, 5>{145, 0, 0, 0, 0}));
  const auto b = oi::drive_direct(-1, 1);
  EXPECT_EQ(b, (std::array<uint8_t, 5>{145, 0x00, 0x01, 0xFF, 0xFF}));
}

TEST(RunOpenInterface, DriveDirectClampsTo500) {
  const auto b = oi::drive_direct(-900, 700);
  EXPECT_EQ(b[1], 0x01);  // 500 = 0x01F4
  EXPECT_EQ(b[2], 0xF4);
  EXPECT_EQ(b[3], 0xFE);  // -500 = 0xFE0C
  EXPECT_EQ(b[4], 0x0C);
}


TEST(RunOpenInterface, DecodesFramesAcrossChunks) {
  oi::StreamDecoder d;
  std::vector<uint8_t> bytes = kerf::test::stream_frame(0, 0);
  const auto second = kerf::test::stream_frame(0x01 | 0x08, 0x10);  // bump right, drop left, left overcurrent
  bytes.insert(bytes.end(), second.begin(), second.end());
  const auto a = d.feed(std::span(bytes).first(4));
  EXPECT_TRUE(a.empty());
  const auto b = d.feed(std::span(bytes).subspan(4));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_FALSE(b[0].bump() || b[0].wheel_drop() || b[0].overcurrent());
  EXPECT_TRUE(b[1].bump_right);
  EXPECT_FALSE(b[1].bump_left);
  EXPECT_TRUE(b[1].drop_left);
  EXPECT_TRUE(b[1].overcurrent_left);
  EXPECT_FALSE(b[1].overcurrent_right);
  EXPECT_EQ(d.bad_frames(), 0u);
}

TEST(RunOpenInterface, RejectsBadChecksumAndResynchronises) {
  oi::StreamDecoder d;
  std::vector<uint8_t> bad = kerf::test::stream_frame(0x02, 0);
  bad.back() ^= 0x01;  // break the checksum
  std::vector<uint8_t> bytes{0x55, 0x13};  // noise, including a stray header byte
  bytes.insert(bytes.end(), bad.begin(), bad.end());
  // The stream goes on: a stray 19 read as a header (n = 19) is judged once 22 bytes came.
  const auto good = kerf::test::stream_frame(0x02, 0x08);
  for (int i = 0; i < 3; ++i) bytes.insert(bytes.end(), good.begin(), good.end());
  const auto frames = d.feed(bytes);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_TRUE(frames[0].bump_left);
  EXPECT_TRUE(frames[0].overcurrent_right);
  EXPECT_GE(d.bad_frames(), 1u);
}

TEST(RunOpenInterface, UnknownPacketIsNotAFrame) {
  oi::StreamDecoder d;
  std::vector<uint8_t> f{19, 2, 9, 0};  // packet 9 (a cliff sensor) was never asked for
  unsigned sum = 0;
  for (uint8_t b : f) sum += b;
  f.push_back(static_cast<uint8_t>((256 - (sum & 0xFF)) & 0xFF));
  EXPECT_TRUE(d.feed(f).empty());
  EXPECT_EQ(d.bad_frames(), 1u);
}
