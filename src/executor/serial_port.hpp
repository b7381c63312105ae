// A serial port in raw 8N1 mode (termios), with writes and reads that wait at most a given
// time. Works the same on a real UART, a USB adaptor or a pseudo-terminal.
//
// How to use it: SerialPort port("/dev/ttyUSB0", 57600); port.write(bytes, 0.1);
// n = port.read(buffer, 0.02). It does not know the Open Interface (open_interface.hpp) and
// does no locking: one writer at a time (robot_link.hpp serialises them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace kerf::executor {

// Opening, configuring, writing or reading failed, or a write timed out.
class SerialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SerialPort {
 public:
  // Opens and configures the device: raw, 8 data bits, no parity, 1 stop bit, no flow
  // control, the given baud. Throws SerialError.
  SerialPort(const std::string& device, int baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Writes every byte, waiting at most `timeout_wall_s` wall seconds in all for room.
  // Throws SerialError on failure or timeout (some bytes may have gone).
  void write(std::span<const uint8_t> bytes, double timeout_wall_s);

  // Reads what is there, waiting at most `timeout_wall_s` for the first byte; 0 on timeout.
  // Throws SerialError when the device fails or hangs up.
  size_t read(std::span<uint8_t> buffer, double timeout_wall_s);

  // Waits (at most `timeout_wall_s`) until the bytes written have left the output queue.
  // Returns false if some are still queued.
  bool drain(double timeout_wall_s);

  const std::string& device() const { return device_; }

 private:
  std::string device_;
  int fd_ = -1;
};

}  // namespace kerf::executor
