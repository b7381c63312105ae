#include "executor/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

namespace kerf::executor {

namespace {

speed_t speed_for(int baud) {
  switch (baud) {
    case 300: return B300;
    case 600: return B600;
    case 1200: return B1200;
    case 2400: return B2400;
    case 4800: return B4800;
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    default: throw SerialError("baud " + std::to_string(baud) + " is not supported by this port");
  }
}

std::string why(const std::string& device, const char* what) {
  return device + ": " + what + ": " + std::strerror(errno);
}

using WallClock = std::chrono::steady_clock;

int remaining_ms(WallClock::time_point deadline) {
  const auto left = std::chrono::duration<double, std::milli>(deadline - WallClock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::ceil(left));
}

WallClock::time_point after(double seconds) {
  return WallClock::now() + std::chrono::duration_cast<WallClock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

SerialPort::SerialPort(const std::string& device, int baud) : device_(device) {
  const speed_t speed = speed_for(baud);
  fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw SerialError(why(device, "cannot open"));
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) {
    const std::string msg = why(device, "not a serial port");
    ::close(fd_);
    throw SerialError(msg);
  }
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const std::string msg = why(device, "cannot configure");
    ::close(fd_);
    throw SerialError(msg);
  }
  ::tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write(std::span<const uint8_t> bytes, double timeout_wall_s) {
  const auto deadline = after(timeout_wall_s);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)
      throw SerialError(why(device_, "write failed"));
    pollfd p{fd_, POLLOUT, 0};
    const int ms = remaining_ms(deadline);
    if (ms == 0 || ::poll(&p, 1, ms) == 0) throw SerialError(device_ + ": write timed out");
    if (p.revents & (POLLERR | POLLHUP)) throw SerialError(device_ + ": link closed");
  }
}

size_t SerialPort::read(std::span<uint8_t> buffer, double timeout_wall_s) {
  pollfd p{fd_, POLLIN, 0};
  const int ms = static_cast<int>(std::ceil(timeout_wall_s * 1000.0));
  const int r = ::poll(&p, 1, ms);
  if (r < 0) {
    if (errno == EINTR) return 0;
    throw SerialError(why(device_, "poll failed"));
  }
  if (r == 0) return 0;
  if (p.revents & POLLIN) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n > 0) return static_cast<size_t>(n);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
    if (n < 0) throw SerialError(why(device_, "read failed"));
  }
  if (p.revents & (POLLERR | POLLHUP | POLLNVAL)) throw SerialError(device_ + ": link closed");
  return 0;
}

bool SerialPort::drain(double timeout_wall_s) {
  // tcdrain() could block for ever on a link nobody reads; poll the queue instead.
  constexpr auto kPollEvery = std::chrono::milliseconds(5);  // fine enough for a 5-byte command
  const auto deadline = after(timeout_wall_s);
  for (;;) {
    int queued = 0;
    if (::ioctl(fd_, TIOCOUTQ, &queued) != 0) return true;  // unknown: nothing more to do
    if (queued == 0) return true;
    if (WallClock::now() >= deadline) return false;
    std::this_thread::sleep_for(kPollEvery);
  }
}

}  // namespace kerf::executor
