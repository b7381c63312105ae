// The pose feed: UDP datagrams on loopback, one ASCII line `t x y theta [quality]` each
// (docs/executor.md), received on a thread of its own. Keeps the recent good poses with
// their arrival times, unwraps the heading, and notices jumps between consecutive poses.
//
// How to use it:
//   1. PoseFeed feed(port, settings, clock)  (port 0 picks a free one: feed.port() says which)
//   2. feed.start();
//   3. each control period: feed.snapshot(window) gives the latest pose, its arrival time,
//      the poses that arrived in the last `window` seconds, and any jump seen.
// It does not judge staleness (the loop compares arrival times with its clock) and does not
// filter noise beyond what the caller does with the recent poses.
#pragma once

#include <atomic>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "executor/clock.hpp"
#include "executor/run_options.hpp"

namespace kerf::executor {

struct PoseDatagram {
  double t = 0.0;      // s, the sender's clock
  double x = 0.0;      // mm
  double y = 0.0;      // mm
  double theta = 0.0;  // rad, any branch
  double quality = 1.0;
};

// One datagram's text. nullopt unless it is exactly 4 or 5 numbers separated by single
// spaces (finite, quality in [0, 1]) with at most one '\n' at the end.
std::optional<PoseDatagram> parse_pose_datagram(std::string_view text);

struct PoseSample {
  double arrival = 0.0;  // clock s
  double x = 0.0, y = 0.0, theta = 0.0;  // mm, mm, rad (unwrapped)
};

struct PoseSnapshot {
  std::optional<PoseSample> latest;
  std::vector<PoseSample> recent;  // arrived within the window, oldest first
  bool jumped = false;             // a jump was seen (latched)
  std::string jump_message;
  size_t good = 0, bad = 0, low_quality = 0;
  double last_look = -1.0;  // clock s the receiver last found the socket quiet or read it
};

class PoseFeed {
 public:
  // Binds 127.0.0.1:port (0 = any free port). Throws std::runtime_error if it cannot.
  PoseFeed(int port, const PoseSettings& settings, Clock& clock);
  ~PoseFeed();
  PoseFeed(const PoseFeed&) = delete;
  PoseFeed& operator=(const PoseFeed&) = delete;

  int port() const { return port_; }
  void start();
  void stop();
  PoseSnapshot snapshot(double window) const;

  // Feeds one datagram as if it had arrived now (the receiver thread's path; tests use it).
  void accept(std::string_view text);

 private:
  void receive_loop();

  PoseSettings settings_;
  Clock& clock_;
  int fd_ = -1;
  int port_ = 0;
  std::atomic<bool> running_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  std::deque<PoseSample> samples_;  // guarded by mutex_
  PoseSnapshot counts_;             // jump and counters; guarded by mutex_
};

}  // namespace kerf::executor
