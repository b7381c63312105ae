#include "executor/open_interface.hpp"

#include <algorithm>

namespace kerf::executor::oi {

namespace {

void put_i16(uint8_t* at, int value) {
  const int v = std::clamp(value, -kWheelLimit, kWheelLimit);
  const auto u = static_cast<uint16_t>(static_cast<int16_t>(v));
  at[0] = static_cast<uint8_t>(u >> 8);
  at[1] = static_cast<uint8_t>(u & 0xFF);
}

// Frames longer than this are noise: two one-byte packets need 4 bytes.
constexpr size_t kMaxPayload = 64;

}  // namespace

std::array<uint8_t, 5> drive_direct(int left_mm_s, int right_mm_s) {
  std::array<uint8_t, 5> b{byte(Opcode::DriveDirect), 0, 0, 0, 0};
  put_i16(&b[1], right_mm_s);
  put_i16(&b[3], left_mm_s);
  return b;
}

std::vector<uint8_t> stream_bumps_and_overcurrents() {
  return {byte(Opcode::Stream), 2, byte(Packet::BumpsDrops), byte(Packet::Overcurrents)};
}

std::array<uint8_t, 2> pause_stream() { return {byte(Opcode::PauseResume), 0}; }

bool parse_packets(std::span<const uint8_t> payload, SensorState& out) {
  size_t i = 0;
  while (i < payload.size()) {
    const uint8_t id = payload[i++];
    if (i >= payload.size()) return false;
    const uint8_t b = payload[i++];
    switch (static_cast<Packet>(id)) {
      case Packet::BumpsDrops:
        out.bump_right = b & 0x01;
        out.bump_left = b & 0x02;
        out.drop_right = b & 0x04;
        out.drop_left = b & 0x08;
        out.drop_caster = b & 0x10;
        break;
      case Packet::Overcurrents:
        out.overcurrent_left = b & 0x10;
        out.overcurrent_right = b & 0x08;
        break;
      default: return false;  // a packet we did not ask for: cannot know its size
    }
  }
  return true;
}

std::optional<bool> StreamDecoder::try_frame(SensorState& out) {
  if (buf_.size() < 2) return std::nullopt;
  const size_t n = buf_[1];
  if (n == 0 || n > kMaxPayload) return false;
  if (buf_.size() < n + 3) return std::nullopt;
  unsigned sum = 0;
  for (size_t i = 0; i < n + 3; ++i) sum += buf_[i];
  if ((sum & 0xFF) != 0) return false;
  SensorState s;
  if (!parse_packets(std::span(buf_).subspan(2, n), s)) return false;
  out = s;
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(n + 3));
  return true;
}

std::vector<SensorState> StreamDecoder::feed(std::span<const uint8_t> bytes) {
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
  std::vector<SensorState> frames;
  for (;;) {
    const auto start = std::find(buf_.begin(), buf_.end(), kFrameHeader);
    buf_.erase(buf_.begin(), start);
    SensorState s;
    const std::optional<bool> r = try_frame(s);
    if (!r) break;
    if (*r) {
      frames.push_back(s);
    } else {
      ++bad_;
      buf_.erase(buf_.begin());  // not a frame: look for the next header
    }
  }
  return frames;
}

}  // namespace kerf::executor::oi
