// The live status line on a terminal: one line rewritten in place (\r), at most a few times
// a second, saying how far the run is, what it is cutting and how well it tracks.
//
// How to use it: StatusLine line(stderr_is_a_terminal); line.update(...) every period;
// line.finish() before printing anything else. Disabled, it prints nothing.
#pragma once

#include <chrono>
#include <cstdio>

namespace kerf::executor {

struct StatusFigures {
  double progress = 0.0, end = 0.0;  // plan s
  int section = -1;
  char kind = 'L';
  double cross_track = 0.0, peak = 0.0;  // mm
  const char* status = "ok";
};

class StatusLine {
 public:
  StatusLine(bool enabled, double wall_per_second, std::FILE* out = stderr);
  void update(const StatusFigures& f);
  void finish();

 private:
  bool enabled_;
  double wall_per_second_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point last_{};
  bool drawn_ = false;
};

}  // namespace kerf::executor
