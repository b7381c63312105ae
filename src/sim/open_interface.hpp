// The iRobot Create Open Interface as the simulated robot hears it: a byte-at-a-time parser
// of the opcodes kerf-run uses (docs/executor.md) plus Drive and Sensors.
// It only decodes: it does NOT change modes, move wheels or log (the Simulator does), and it
// knows nothing of time. Written from the protocol, independently of src/executor.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace kerf::sim {

// The opcodes it parses; any other byte is an unknown command.
enum class Opcode : std::uint8_t {
  Start = 128,
  Safe = 131,
  Full = 132,
  Drive = 137,        // velocity + radius: parsed, unsupported
  Sensors = 142,      // one packet id, answered once
  DriveDirect = 145,  // right then left, int16 big-endian mm/s
  Stream = 148,       // N, then N packet ids
  PauseResume = 150,  // 0 pause, 1 resume
};

// The Open Interface's wheel speed limit (mm/s) for Drive Direct.
inline constexpr int kDriveDirectLimit = 500;

enum class CommandKind { Start, Safe, Full, DriveDirect, Drive, Stream, PauseResume, Sensors, Unknown };

struct Command {
  CommandKind kind = CommandKind::Unknown;
  int right = 0, left = 0;           // DriveDirect: mm/s, clamped to +-500
  int raw_right = 0, raw_left = 0;   // DriveDirect as sent (to say a value was clamped)
  std::vector<std::uint8_t> ids;     // Stream: the packet ids; Sensors: the one id
  std::uint8_t value = 0;            // PauseResume: the data byte; Unknown: the opcode
};

// Usage: construct once per link; call feed() with every received byte in order; each call
// returns a Command when that byte completes one. A command split across reads simply
// completes later. An unknown opcode comes back at once as Command{Unknown, value = byte}:
// that byte is skipped and the next is read as an opcode.
class OiParser {
 public:
  std::optional<Command> feed(std::uint8_t byte);
  // True between the opcode of a command and its last data byte.
  bool mid_command() const { return state_ != State::Opcode; }

 private:
  enum class State { Opcode, Data, StreamCount, StreamIds };
  std::optional<Command> complete();

  State state_ = State::Opcode;
  std::uint8_t opcode_ = 0;
  std::vector<std::uint8_t> data_;
  std::size_t needed_ = 0;  // data bytes still to come in State::Data / StreamIds
};

}  // namespace kerf::sim
