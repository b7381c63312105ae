// kerf's two logs (docs/executor.md): a kerf-run run log and a kerf-sim truth log, told apart
// by their headers, as plain value types, the run log's status words, and one reader. kerf-run
// writes its statuses with these words; kerf diff and kerf view read logs with this reader.
//
// The reader does not judge the motion (kerf diff's matcher does); it checks that every
// row is whole and well formed, that time does not run backwards, and it keeps what the
// comments say (the program's SHA-256, `# stopped` reasons). A last line without its end of
// line (a run that crashed mid-write) is dropped with a warning; anything else wrong is an
// InputError naming the file, the line and the reason.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kerf::formats {

enum class LogKind { Run, Truth };

// kerf-run's row statuses, in the order docs/executor.md lists them.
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
inline constexpr size_t kRunStatusCount = static_cast<size_t>(RunStatus::Watchdog) + 1;

const char* status_name(RunStatus status);  // the log's word, e.g. "solve_failed"
std::optional<RunStatus> parse_status(std::string_view word);
bool is_stop(RunStatus status);  // done and every abort: the run's last row

// kerf-sim's Open Interface mode column.
enum class OiMode { Off, Passive, Safe, Full };
const char* mode_name(OiMode mode);  // the truth log's word, e.g. "full"

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// One logged period. Fields a log kind does not carry are NaN.
struct LogRow {
  double t = 0.0;  // s on the log's own clock
  // Pose of the blade point: measured (run log) or true (truth log); mm, mm, rad. A run log
  // may hold NaN here before the first pose arrives.
  double x = kNoValue, y = kNoValue, theta = kNoValue;
  double ul_ff = kNoValue, ur_ff = kNoValue;    // feed-forward, mm/s (run log)
  double ul_cmd = kNoValue, ur_cmd = kNoValue;  // commanded, mm/s (both kinds)
  double ul_actual = kNoValue, ur_actual = kNoValue;  // actual wheel speeds, mm/s (truth log)
  double solve_ms = kNoValue;                   // MPC solve time, ms (run log)
  // Run log only: the reference pose (mm, mm, rad), the logged signed cross-track error (mm,
  // left positive) and `progress`, the plan time tracked (s; NaN without that column).
  double x_ref = kNoValue, y_ref = kNoValue, theta_ref = kNoValue;
  double cross_track = kNoValue;
  double progress = kNoValue;
  RunStatus status = RunStatus::Ok;             // run log only
  OiMode mode = OiMode::Full;                   // truth log only (when the column is there)
};

// A `# stopped REASON: message` line of a run log.
struct StopNote {
  std::string reason;   // as written, e.g. "pose_stale"
  std::string message;  // the words after the colon
};

struct Log {
  std::string path;
  LogKind kind = LogKind::Run;
  std::vector<LogRow> rows;
  std::vector<StopNote> stops;
  std::optional<std::string> program_file;    // `# program FILE sha256 HEX` (run log)
  std::optional<std::string> program_sha256;
  std::vector<std::string> warnings;          // e.g. the dropped truncated last line
};

// The run log's first line and column header (extra columns may follow the header's).
inline constexpr std::string_view kRunLogMagic = "# kerf-run-log 1";
inline constexpr std::string_view kRunLogHeader =
    "t,x_ref,y_ref,theta_ref,x,y,theta,ul_ff,ur_ff,ul,ur,cross_track,solve_ms,status";
// A truth log's header starts with these columns; ul_cmd, ur_cmd and mode are read by name.
inline constexpr std::string_view kTruthLogHeader = "t,x,y,theta,ul,ur";

// Reads either kind. Throws formats::InputError (file, "line N", reason) for a file that is
// not a log of either kind (saying what it looks like, e.g. "a kerf trajectory, not a log"),
// an unsupported version, a bad row, or time running backwards.
Log read_log(const std::string& path);

// What a file that is not a kerf log looks like, from its first line ("a kerf trajectory",
// "a JSON file", ...), for error messages.
std::string describe_foreign(std::string_view first_line);

}  // namespace kerf::formats
