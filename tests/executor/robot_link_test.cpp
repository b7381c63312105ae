// The Open Interface session over a real pseudo-terminal: the start-up bytes, Drive Direct,
// the stop's order (pause, then zero, then silence whoever asks), the sensor stream read
// back; and the watchdog sending zero for a silent loop.
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <atomic>
#include <string>
#include <vector>

#include "executor/robot_link.hpp"
#include "executor/watchdog.hpp"
#include "tests/executor/stream_frame.hpp"

using namespace kerf::executor;

namespace {

// The robot's end of a pseudo-terminal pair.
struct Pty {
  int master = -1, slave = -1;
  std::string device;
  Pty() {
    char name[128];
    if (::openpty(&master, &slave, name, nullptr, nullptr) == 0) device = name;
  }
  ~Pty() {
    ::close(master);
    ::close(slave);
  }
  // Everything the master can read within a short wait.
  std::vector<uint8_t> drain() {
    std::vector<uint8_t> out;
    uint8_t buf[256];
    pollfd p{master, POLLIN, 0};
    while (::poll(&p, 1, 100) > 0) {
      const ssize_t n = ::read(master, buf, sizeof buf);
      if (n <= 0) break;
      out.insert(out.end(), buf, buf + n);
    }
    return out;
  }
};


}  // namespace

TEST(RunRobotLink, StartDriveStopBytesInOrder) {
  Pty pty;
  ASSERT_FALSE(pty.device.empty());
  ScaledClock clock;
  SerialPort port(pty.device, 57600);
  RobotLink link(port, LinkSettings{}, clock);
  link.start();
  EXPECT_EQ(pty.drain(), (std::vector<uint8_t>{128, 131, 148, 2, 7, 14}));
  link.drive(-200, 200);
  EXPECT_EQ(pty.drain(), (std::vector<uint8_t>{145, 0x00, 0xC8, 0xFF, 0x38}));
  EXPECT_TRUE(link.stop());
  // After the stop nothing more goes out, from the loop or the watchdog.
  link.drive(100, 100);
  EXPECT_TRUE(link.send_zero());
  EXPECT_TRUE(link.stop());
  EXPECT_EQ(pty.drain(), (std::vector<uint8_t>{150, 0, 145, 0, 0, 0, 0}));
  link.finish(0.0);
}

TEST(RunRobotLink, FullModeWithoutSensors) {
  Pty pty;
  ScaledClock clock;
  SerialPort port(pty.device, 57600);
  LinkSettings s;
  s.mode = OiMode::Full;
  s.sensors = false;
  RobotLink link(port, s, clock);
  link.start();
  link.stop();
  EXPECT_EQ(pty.drain(), (std::vector<uint8_t>{128, 132, 145, 0, 0, 0, 0}));  // no stream, no pause
  link.finish(0.0);
}

TEST(RunRobotLink, ReadsTheSensorStream) {
  Pty pty;
  ScaledClock clock;
  SerialPort port(pty.device, 57600);
  RobotLink link(port, LinkSettings{}, clock);
  link.start();
  std::vector<uint8_t> bytes = kerf::test::stream_frame(0, 0);
  const auto bump = kerf::test::stream_frame(0x02, 0x08);  // left bumper, right wheel overcurrent
  bytes.insert(bytes.end(), bump.begin(), bump.end());
  ASSERT_EQ(::write(pty.master, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  SensorReport r;
  for (int i = 0; i < 500 && r.frames < 2; ++i) {  // the reader thread takes its time
    ::usleep(2000);
    r = link.sensors();
  }
  EXPECT_EQ(r.frames, 2u);
  EXPECT_TRUE(r.latched.bump_left);
  EXPECT_TRUE(r.latched.overcurrent_right);
  EXPECT_FALSE(r.latched.wheel_drop());
  EXPECT_GE(r.last_frame, 0.0);
  link.stop();
  link.finish(0.0);
}

TEST(RunRobotLink, NoSuchDeviceIsASerialError) {
  EXPECT_THROW(SerialPort("/nonexistent/tty", 57600), SerialError);
}

TEST(RunWatchdog, SendsZeroWhenTheLoopFallsSilent) {
  ScaledClock clock(50.0);  // 0.2 s of its time is 4 ms of the wall's
  std::atomic<int> zeros{0};
  Watchdog dog(clock, 0.2, [&] { ++zeros; });
  dog.start();
  for (int i = 0; i < 1000 && !dog.fired(); ++i) ::usleep(1000);
  dog.stop();
  EXPECT_TRUE(dog.fired());
  EXPECT_GE(zeros.load(), 1);
}
