#include "sim/open_interface.hpp"

#include <algorithm>

namespace kerf::sim {

namespace {

int int16_big_endian(std::uint8_t high, std::uint8_t low) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>((high << 8) | low));
}

// Data bytes after the opcode, for the fixed-length commands; -1: not fixed-length.
int data_length(std::uint8_t op) {
  switch (static_cast<Opcode>(op)) {
    case Opcode::Start:
    case Opcode::Safe:
    case Opcode::Full: return 0;
    case Opcode::Drive:
    case Opcode::DriveDirect: return 4;
    case Opcode::Sensors:
    case Opcode::PauseResume: return 1;
    default: return -1;
  }
}

}  // namespace

std::optional<Command> OiParser::feed(std::uint8_t byte) {
  switch (state_) {
    case State::Opcode: {
      opcode_ = byte;
      data_.clear();
      if (static_cast<Opcode>(byte) == Opcode::Stream) {
        state_ = State::StreamCount;
        return std::nullopt;
      }
      const int n = data_length(byte);
      if (n < 0) {
        Command unknown;
        unknown.value = byte;  // kind Unknown
        return unknown;
      }
      if (n == 0) return complete();
      needed_ = static_cast<std::size_t>(n);
      state_ = State::Data;
      return std::nullopt;
    }
    case State::StreamCount:
      needed_ = byte;
      if (needed_ == 0) return complete();
      state_ = State::StreamIds;
      return std::nullopt;
    case State::Data:
    case State::StreamIds:
      data_.push_back(byte);
      if (--needed_ > 0) return std::nullopt;
      return complete();
  }
  return std::nullopt;
}

std::optional<Command> OiParser::complete() {
  state_ = State::Opcode;
  Command c;
  switch (static_cast<Opcode>(opcode_)) {
    case Opcode::Start: c.kind = CommandKind::Start; break;
    case Opcode::Safe: c.kind = CommandKind::Safe; break;
    case Opcode::Full: c.kind = CommandKind::Full; break;
    case Opcode::Drive: c.kind = CommandKind::Drive; break;
    case Opcode::DriveDirect:
      c.kind = CommandKind::DriveDirect;
      c.raw_right = int16_big_endian(data_[0], data_[1]);
      c.raw_left = int16_big_endian(data_[2], data_[3]);
      c.right = std::clamp(c.raw_right, -kDriveDirectLimit, kDriveDirectLimit);
      c.left = std::clamp(c.raw_left, -kDriveDirectLimit, kDriveDirectLimit);
      break;
    case Opcode::Stream:
      c.kind = CommandKind::Stream;
      c.ids = data_;
      break;
    case Opcode::Sensors:
      c.kind = CommandKind::Sensors;
      c.ids = data_;
      break;
    case Opcode::PauseResume:
      c.kind = CommandKind::PauseResume;
      c.value = data_[0];
      break;
    default: c.value = opcode_; break;
  }
  return c;
}

}  // namespace kerf::sim
