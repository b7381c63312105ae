// The simulated robot as a whole, on its own clock: bytes in from the serial link, Open
// Interface commands applied after the link's latency, the robot stepped at 1 kHz, and at
// their periods the truth rows (10 ms), the pose feed (1/rate) and the sensor stream (15 ms).
// Driven by whoever owns time: advance_to(t) runs every step up to t, so unit tests step it
// without real time and the run loop steps it with a scaled wall clock.
// Does NOT touch files, sockets or terminals: what it emits goes to a SimOutputs.
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "sim/faults.hpp"
#include "sim/open_interface.hpp"
#include "sim/pose_feed.hpp"
#include "sim/rate_log.hpp"
#include "sim/robot.hpp"
#include "sim/sim_profile.hpp"

namespace kerf::sim {

struct SimSetup {
  SimProfile profile;
  Pose start;
  std::vector<Fault> faults;
  std::uint64_t seed = 0;  // of the pose noise
};

// Where the simulator's output goes (the run loop: the pty, UDP, the truth log).
class SimOutputs {
 public:
  virtual ~SimOutputs() = default;
  virtual void serial(std::span<const std::uint8_t> bytes) = 0;  // to the link
  virtual void pose(const std::string& line) = 0;                // one datagram
  virtual void truth(double t, const Robot& robot) = 0;          // one truth row
};

// Usage: Simulator sim(setup, outputs, log); then, as time goes on, advance_to(t) and
// receive(bytes) for what the link delivered at now(). Ask serial_frozen() before reading
// the link (a frozen robot neither reads nor sends) and next_event() to know how long to
// sleep. mute(true) stops the feed and the link (the truth log goes on).
class Simulator {
 public:
  static constexpr double kStep = 0.001;          // s: the integration runs at 1 kHz
  static constexpr std::int64_t kTruthSteps = 10;   // truth row every 10 ms (docs/executor.md)
  static constexpr std::int64_t kStreamSteps = 15;  // the Create streams every 15 ms

  Simulator(const SimSetup& setup, SimOutputs& out, RateLog& log);

  // Runs every step whose time n * kStep is <= t.
  void advance_to(double t);
  // Bytes that arrived now: they reach the parser link_latency later.
  void receive(std::span<const std::uint8_t> bytes);

  double now() const { return static_cast<double>(next_ - 1) * kStep; }  // last step run
  double next_event() const;  // time of the next step that emits or applies anything
  bool serial_frozen() const { return faults_.serial_frozen(static_cast<double>(next_) * kStep); }
  bool start_seen() const { return start_seen_; }
  bool streaming() const { return streaming_ && !stream_ids_.empty(); }
  void mute(bool on) { muted_ = on; }
  const Robot& robot() const { return robot_; }

 private:
  void step();
  void apply(const Command& c, double t);
  void set_stream(const std::vector<std::uint8_t>& ids, double t);
  void answer_sensors(std::uint8_t id, double t);
  bool has_output(std::int64_t n) const;

  SimOutputs& out_;
  RateLog& log_;
  FaultSchedule faults_;
  Robot robot_;
  PoseFeed feed_;
  OiParser parser_;
  std::int64_t next_ = 0;             // the next step to run
  std::int64_t link_steps_ = 0;       // link latency in steps
  struct Pending {
    std::int64_t due;                 // step at which the byte reaches the parser
    std::uint8_t byte;
  };
  std::deque<Pending> pending_;
  std::vector<std::uint8_t> stream_ids_;
  bool streaming_ = false;
  bool start_seen_ = false;
  bool muted_ = false;
};

}  // namespace kerf::sim
