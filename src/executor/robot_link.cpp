#include "executor/robot_link.hpp"

#include <array>

namespace kerf::executor {

namespace {
// How long one read waits (wall s): short, so finish() is quick, long enough not to spin.
constexpr double kReadWaitWall = 0.01;
}  // namespace

RobotLink::RobotLink(SerialPort& port, const LinkSettings& settings, Clock& clock)
    : port_(port), settings_(settings), clock_(clock) {}

RobotLink::~RobotLink() {
  stop();
  reading_ = false;
  if (reader_.joinable()) reader_.join();
}

void RobotLink::write_locked(std::span<const uint8_t> bytes) {
  port_.write(bytes, settings_.write_timeout * clock_.wall_per_second());
}

void RobotLink::start() {
  std::lock_guard lock(write_mutex_);
  const oi::Opcode mode = settings_.mode == OiMode::Full ? oi::Opcode::Full : oi::Opcode::Safe;
  const std::array<uint8_t, 2> start{oi::byte(oi::Opcode::Start), oi::byte(mode)};
  write_locked(std::span(start).first(1));
  write_locked(std::span(start).subspan(1));
  if (settings_.sensors) {
    const auto stream = oi::stream_bumps_and_overcurrents();
    write_locked(stream);
    stream_started_ = clock_.now();
  }
  reading_ = true;
  reader_ = std::thread([this] { read_loop(); });
}

void RobotLink::drive(int left_mm_s, int right_mm_s) {
  std::lock_guard lock(write_mutex_);
  if (stopped_) return;
  write_locked(oi::drive_direct(left_mm_s, right_mm_s));
}

bool RobotLink::send_zero() {
  std::lock_guard lock(write_mutex_);
  if (stopped_) return true;
  try {
    write_locked(oi::drive_direct(0, 0));
    return true;
  } catch (const SerialError&) {
    return false;
  }
}

bool RobotLink::stop() {
  std::lock_guard lock(write_mutex_);
  if (stopped_) return true;
  stopped_ = true;
  bool ok = true;
  // The pause first: the zero must be the last bytes on the link.
  if (settings_.sensors) {
    try {
      write_locked(oi::pause_stream());
    } catch (const SerialError&) {
      ok = false;
    }
  }
  try {
    write_locked(oi::drive_direct(0, 0));
  } catch (const SerialError&) {
    ok = false;
  }
  return ok;
}

void RobotLink::finish(double linger) {
  // A pseudo-terminal or a USB adaptor reports its queue empty while the robot may not have
  // acted yet (or is frozen and will thaw): keep the link open for the whole linger, so the
  // zero is taken before the other end sees the link close.
  const double until = clock_.now() + linger;
  port_.drain(linger * clock_.wall_per_second());
  clock_.sleep_until(until);
  reading_ = false;
  if (reader_.joinable()) reader_.join();
}

SensorReport RobotLink::sensors() const {
  std::lock_guard lock(sensor_mutex_);
  return report_;
}

void RobotLink::read_loop() {
  oi::StreamDecoder decoder;
  std::array<uint8_t, 256> buf{};
  while (reading_) {
    size_t n = 0;
    try {
      n = port_.read(buf, kReadWaitWall);
    } catch (const SerialError& e) {
      std::lock_guard lock(sensor_mutex_);
      report_.read_error = e.what();
      return;
    }
    const double looked = clock_.now();
    if (n == 0) {
      std::lock_guard lock(sensor_mutex_);
      report_.last_look = looked;
      continue;
    }
    const auto frames = decoder.feed(std::span(buf).first(n));
    std::lock_guard lock(sensor_mutex_);
    report_.last_look = looked;
    for (const oi::SensorState& s : frames) {
      oi::SensorState& l = report_.latched;
      l.bump_left |= s.bump_left;
      l.bump_right |= s.bump_right;
      l.drop_left |= s.drop_left;
      l.drop_right |= s.drop_right;
      l.drop_caster |= s.drop_caster;
      l.overcurrent_left |= s.overcurrent_left;
      l.overcurrent_right |= s.overcurrent_right;
      ++report_.frames;
    }
    if (!frames.empty()) report_.last_frame = clock_.now();
    report_.bad_frames = decoder.bad_frames();
  }
}

}  // namespace kerf::executor
