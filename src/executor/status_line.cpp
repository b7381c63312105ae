#include "executor/status_line.hpp"

#include <cmath>

namespace kerf::executor {

namespace {
// Four updates a second read well and cost nothing.
constexpr auto kEvery = std::chrono::milliseconds(250);
}  // namespace

StatusLine::StatusLine(bool enabled, double wall_per_second, std::FILE* out)
    : enabled_(enabled), wall_per_second_(wall_per_second), out_(out) {}

void StatusLine::update(const StatusFigures& f) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < kEvery) return;
  last_ = now;
  drawn_ = true;
  const double pct = f.end > 0 ? 100.0 * f.progress / f.end : 100.0;
  const double left = std::max(0.0, (f.end - f.progress) * wall_per_second_);
  const int minutes = static_cast<int>(left / 60.0);
  const int seconds = static_cast<int>(std::fmod(left, 60.0));
  std::fprintf(out_, "\r%5.1f%%  %d:%02d left  section %d (%c)  cross-track %+5.1f mm, peak %4.1f mm  %-12s",
               pct, minutes, seconds, f.section, f.kind, f.cross_track, f.peak, f.status);
  std::fflush(out_);
}

void StatusLine::finish() {
  if (enabled_ && drawn_) std::fputc('\n', out_);
  drawn_ = false;
}

}  // namespace kerf::executor
