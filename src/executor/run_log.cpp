#include "executor/run_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "formats/atomic_file.hpp"
#include "formats/input_error.hpp"

namespace kerf::executor {

RunLog::RunLog(const std::string& path, bool append)
    : path_(path), file_(std::fopen(path.c_str(), append ? "a" : "w")) {
  if (!file_) throw formats::WriteError(path, std::strerror(errno));
}

void RunLog::line(const std::string& text) {
  std::fputs(text.c_str(), file_.get());
  std::fputc('\n', file_.get());
  std::fflush(file_.get());
}

void RunLog::comment(const std::string& text) { line("# " + text); }

void RunLog::header() { line(kRunLogHeader); }

void RunLog::row(const RunRow& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%.4f,%.4f,%.4f,%.6f,%.4f,%.4f,%.6f,%.3f,%.3f,%.0f,%.0f,%.4f,%.3f,%s,%.4f,%d,%c", r.t,
                r.x_ref, r.y_ref, r.theta_ref, r.x, r.y, r.theta, r.ul_ff, r.ur_ff, r.ul, r.ur,
                r.cross_track, r.solve_ms, std::string(formats::status_name(r.status)).c_str(), r.progress,
                r.section, r.kind);
  line(buf);
}

void RunLog::stopped(RunStatus status, const std::string& message) {
  comment("stopped " + std::string(formats::status_name(status)) + ": " + message);
}

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

double number(const std::string& path, size_t line, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
    throw formats::InputError(path, "line " + std::to_string(line), "not a number: " + text);
  return v;
}

}  // namespace

LoggedRun read_run_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw formats::InputError(path, "", "cannot read the run log");
  LoggedRun run;
  std::string text;
  size_t n = 0;
  bool header = false;
  constexpr const char* kProgram = "# program ";
  while (std::getline(in, text)) {
    ++n;
    if (n == 1 && text != "# kerf-run-log 1")
      throw formats::InputError(path, "line 1", "not a kerf-run log (no '# kerf-run-log 1')");
    if (text.rfind(kProgram, 0) == 0) {
      const size_t at = text.rfind(" sha256 ");
      if (at != std::string::npos) run.program_sha256 = text.substr(at + 8);
      continue;
    }
    if (text.empty() || text[0] == '#') continue;
    if (!header) {
      if (text != kRunLogHeader) throw formats::InputError(path, "line " + std::to_string(n), "not the run log header");
      header = true;
      continue;
    }
    const std::vector<std::string> f = split(text);
    // A run killed mid-write may leave a partial last line: only whole rows count.
    if (f.size() != 17) continue;
    run.last_t = number(path, n, f[0]);
    run.x = number(path, n, f[4]);
    run.y = number(path, n, f[5]);
    run.theta = number(path, n, f[6]);
    run.last_progress = number(path, n, f[14]);
    const auto status = formats::parse_status(f[13]);
    if (!status) throw formats::InputError(path, "line " + std::to_string(n), "unknown status " + f[13]);
    run.last_status = *status;
    ++run.rows;
  }
  if (run.rows == 0) throw formats::InputError(path, "", "the run log has no rows to resume from");
  return run;
}

}  // namespace kerf::executor
