// The status of one control period in the run log (docs/executor.md), and the stops.
#pragma once

#include <optional>
#include <string_view>

namespace kerf::executor {

enum class RunStatus {
  Ok,
  SolveFailed,  // the MPC failed: the feed-forward was sent
  Waiting,      // the reference clock waits for the robot
  Hold,         // a planned stop
  // Stops: the last row of a run.
  Done,
  AbortCrossTrack,
  PoseStale,
  PoseJump,
  Bump,
  WheelDrop,
  Overcurrent,
  SerialError,
  SerialSilent,
  Signal,
  Watchdog,
};

inline constexpr int kRunStatusCount = static_cast<int>(RunStatus::Watchdog) + 1;

// The log's word for it: ok, solve_failed, ..., watchdog.
std::string_view status_word(RunStatus s);
std::optional<RunStatus> status_from_word(std::string_view word);
inline bool is_stop(RunStatus s) { return s >= RunStatus::Done; }

}  // namespace kerf::executor
