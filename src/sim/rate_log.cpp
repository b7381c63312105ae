#include "sim/rate_log.hpp"

#include <cstdio>

namespace kerf::sim {

void RateLog::say(LogTopic topic, double t, const std::string& message) {
  Topic& s = topics_[static_cast<std::size_t>(topic)];
  if (t - s.last < interval_) {
    ++s.held;
    return;
  }
  char when[32];
  std::snprintf(when, sizeof when, "%.3f", t);
  out_ << "kerf-sim: t=" << when << " s: " << message;
  if (s.held > 0) out_ << " (" << s.held << " similar messages held back)";
  out_ << '\n';
  out_.flush();
  s.last = t;
  s.held = 0;
}

}  // namespace kerf::sim
