// The Open Interface session with the robot over a serial port: start-up, wheel commands
// from the control loop and the watchdog, the sensor stream read on its own thread, and the
// stop that must be the last thing said on the link.
//
// How to use it:
//   1. RobotLink link(port, settings, clock); link.start();  (Start, Safe or Full, Stream)
//   2. Each control period: link.drive(left, right); read link.sensors().
//   3. On every way out: link.stop() (pause the stream, then a zero Drive Direct; after it
//      nothing more is written, whoever asks), then link.finish() (waits for the bytes to
//      leave, stops the reader thread).
// Thread safety: drive(), send_zero() and stop() may be called from any thread.
// It does not decide when to stop: the loop does, from what sensors() says.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "executor/clock.hpp"
#include "executor/open_interface.hpp"
#include "executor/run_options.hpp"
#include "executor/serial_port.hpp"

namespace kerf::executor {

struct SensorReport {
  oi::SensorState latched;     // every flag seen set since start() (a bump stays a bump)
  double last_frame = -1.0;    // clock time of the last valid frame; -1 before the first
  double last_look = -1.0;     // clock time the reader last found the link quiet or read it:
                               // silence counts only up to here (a starved reader saw nothing)
  size_t frames = 0;
  size_t bad_frames = 0;
  std::string read_error;      // non-empty once reading failed (the link is gone)
};

class RobotLink {
 public:
  RobotLink(SerialPort& port, const LinkSettings& settings, Clock& clock);
  ~RobotLink();
  RobotLink(const RobotLink&) = delete;
  RobotLink& operator=(const RobotLink&) = delete;

  // Start, then Safe or Full, then (with sensors) the stream; starts the reader thread.
  // Throws SerialError.
  void start();
  // One Drive Direct (mm/s, clamped). Throws SerialError; a no-op once stopped.
  void drive(int left_mm_s, int right_mm_s);
  // The watchdog's zero; returns false if it could not be written. A no-op once stopped.
  bool send_zero();
  // Pause the stream, then a zero Drive Direct: the last bytes on the link. Best effort
  // (returns false if a write failed); idempotent.
  bool stop();
  // After stop(): keep the link open for `linger` clock seconds, so the queued bytes leave
  // and a frozen robot that thaws meanwhile still takes them; then stop the reader thread.
  void finish(double linger);

  SensorReport sensors() const;
  // Clock time of the start of the stream (for the start-up grace), -1 before.
  double stream_started() const { return stream_started_.load(); }

 private:
  void write_locked(std::span<const uint8_t> bytes);
  void read_loop();

  SerialPort& port_;
  LinkSettings settings_;
  Clock& clock_;
  mutable std::mutex write_mutex_;
  bool stopped_ = false;  // guarded by write_mutex_
  mutable std::mutex sensor_mutex_;
  SensorReport report_;   // guarded by sensor_mutex_
  std::atomic<bool> reading_{false};
  std::atomic<double> stream_started_{-1.0};
  std::thread reader_;
};

}  // namespace kerf::executor
