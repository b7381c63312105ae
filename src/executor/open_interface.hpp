// The subset of the iRobot Create Open Interface kerf-run speaks (docs/executor.md): command
// bytes, and a decoder for the sensor stream. Pure byte work: no I/O, no time.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace kerf::executor::oi {

// The commands kerf-run sends, by their opcode byte.
enum class Opcode : uint8_t { Start = 128, Safe = 131, Full = 132, DriveDirect = 145, Stream = 148, PauseResume = 150 };
// The sensor packets it streams, by their id (one data byte each).
enum class Packet : uint8_t { BumpsDrops = 7, Overcurrents = 14 };
constexpr uint8_t byte(Opcode op) { return static_cast<uint8_t>(op); }
constexpr uint8_t byte(Packet id) { return static_cast<uint8_t>(id); }

inline constexpr uint8_t kFrameHeader = 19;  // the first byte of every stream frame
inline constexpr int kWheelLimit = 500;      // mm/s, either wheel

// Drive Direct: 145, right wheel then left, each signed 16-bit big-endian mm/s, clamped to
// [-500, 500].
std::array<uint8_t, 5> drive_direct(int left_mm_s, int right_mm_s);

// Stream packets 7 and 14 every 15 ms.
std::vector<uint8_t> stream_bumps_and_overcurrents();

// Pause (150 0) the stream.
std::array<uint8_t, 2> pause_stream();

// What packets 7 and 14 say.
struct SensorState {
  bool bump_left = false, bump_right = false;
  bool drop_left = false, drop_right = false, drop_caster = false;
  bool overcurrent_left = false, overcurrent_right = false;
  bool bump() const { return bump_left || bump_right; }
  bool wheel_drop() const { return drop_left || drop_right || drop_caster; }
  bool overcurrent() const { return overcurrent_left || overcurrent_right; }
};

// Decodes `19 n id data ... checksum` frames from a byte stream that may start mid-frame,
// lose bytes or carry noise: a frame counts only if its checksum holds and its packets
// parse; otherwise the decoder drops the header byte and looks for the next 19.
//
// How to use it: feed() every chunk read from the port; each call returns the frames that
// completed in it, oldest first.
class StreamDecoder {
 public:
  std::vector<SensorState> feed(std::span<const uint8_t> bytes);
  size_t bad_frames() const { return bad_; }

 private:
  // Some value when buf_ starts with a whole frame (valid or not); nullopt if it needs more.
  std::optional<bool> try_frame(SensorState& out);
  std::vector<uint8_t> buf_;
  size_t bad_ = 0;
};

// Packet 7 and 14 bits into a state; false if the packet list holds an id it cannot size.
bool parse_packets(std::span<const uint8_t> payload, SensorState& out);

}  // namespace kerf::executor::oi
