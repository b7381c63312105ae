// The run log (docs/executor.md): a CSV written and flushed line by line, so that a run that
// dies leaves every period it ran. Also reads back the last row of a log, for --resume.
//
// How to use it: RunLog log(path, append); log.comment("program ..."); ...; log.header();
// log.row(r) every period; log.stopped(status, message) at the end.
// It does not decide what goes in a row: the loop fills RunRow.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "formats/run_log.hpp"

namespace kerf::executor {

// The row statuses and their words are the log format's (formats/run_log.hpp).
using formats::is_stop;
using formats::kRunStatusCount;
using formats::RunStatus;

inline constexpr const char* kRunLogHeader =
    "t,x_ref,y_ref,theta_ref,x,y,theta,ul_ff,ur_ff,ul,ur,cross_track,solve_ms,status,progress,section,kind";

struct RunRow {
  double t = 0.0;  // s since the run started
  double x_ref = 0.0, y_ref = 0.0, theta_ref = 0.0;
  double x = 0.0, y = 0.0, theta = 0.0;  // measured (NaN before the first pose)
  double ul_ff = 0.0, ur_ff = 0.0;       // mm/s
  double ul = 0.0, ur = 0.0;             // mm/s, the commands sent
  double cross_track = 0.0;              // mm, left positive
  double solve_ms = 0.0;
  RunStatus status = RunStatus::Ok;
  double progress = 0.0;                 // s of plan time
  int section = -1;
  char kind = 'L';
};

class RunLog {
 public:
  // Creates (or with append, opens for appending) the file. Throws formats::WriteError.
  RunLog(const std::string& path, bool append);

  void comment(const std::string& text);  // "# text"
  void header();
  void row(const RunRow& r);
  void stopped(RunStatus status, const std::string& message);  // "# stopped WORD: message"
  const std::string& path() const { return path_; }

 private:
  void line(const std::string& text);
  std::string path_;
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Close> file_;
};

// What --resume needs from an earlier log.
struct LoggedRun {
  std::string program_sha256;
  double last_t = 0.0;
  double last_progress = 0.0;
  double x = 0.0, y = 0.0, theta = 0.0;  // the last measured pose
  RunStatus last_status = RunStatus::Ok;
  size_t rows = 0;
};

// Throws formats::InputError(path, "line N", reason) for a file that is not a run log or
// has no rows.
LoggedRun read_run_log(const std::string& path);

}  // namespace kerf::executor
