#include "executor/run_status.hpp"

#include <array>

namespace kerf::executor {

namespace {
constexpr std::array<std::string_view, kRunStatusCount> kWords = {
    "ok",        "solve_failed", "waiting",     "hold",         "done",          "abort_cross_track",
    "pose_stale", "pose_jump",   "bump",        "wheel_drop",   "overcurrent",   "serial_error",
    "serial_silent", "signal",   "watchdog"};
}  // namespace

std::string_view status_word(RunStatus s) { return kWords[static_cast<size_t>(s)]; }

std::optional<RunStatus> status_from_word(std::string_view word) {
  for (size_t i = 0; i < kWords.size(); ++i)
    if (kWords[i] == word) return static_cast<RunStatus>(i);
  return std::nullopt;
}

}  // namespace kerf::executor
