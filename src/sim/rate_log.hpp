// Warnings on standard error that cannot flood it: each topic speaks at most once per
// interval of the simulator's clock and then says how many it held back.
#pragma once

#include <array>
#include <cstddef>
#include <ostream>
#include <string>

namespace kerf::sim {

enum class LogTopic {
  UnknownOpcode, Unsupported, IgnoredDrive, Clamped, Packets, SerialWrite, Count_
};

// Usage: RateLog log(std::cerr); log.say(topic, t, "message") from anywhere in the loop.
class RateLog {
 public:
  // One message per topic per 1 s of the simulator's clock is enough to see what happens.
  static constexpr double kDefaultInterval = 1.0;

  explicit RateLog(std::ostream& out, double interval_s = kDefaultInterval)
      : out_(out), interval_(interval_s) {}

  void say(LogTopic topic, double t, const std::string& message);

 private:
  struct Topic {
    double last = -1e300;
    std::size_t held = 0;
  };
  std::ostream& out_;
  double interval_;
  std::array<Topic, static_cast<std::size_t>(LogTopic::Count_)> topics_{};
};

}  // namespace kerf::sim
