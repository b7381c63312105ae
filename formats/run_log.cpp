// Reads kerf-run run logs and kerf-sim truth logs (docs/executor.md), line by line so a
// 14-hour log is never held as text, with one error per problem (file, line, reason).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "formats/run_log.hpp"

#include "formats/input_error.hpp"

namespace kerf::formats {
namespace {

constexpr const char* kStatusNames[kRunStatusCount] = {
    "ok",        "solve_failed", "waiting",      "hold",         "done",
    "abort_cross_track", "pose_stale", "pose_jump", "bump",     "wheel_drop",
    "overcurrent", "serial_error", "serial_silent", "signal",  "watchdog"};

constexpr std::string_view kRunLogMagicPrefix = "# kerf-run-log ";
constexpr std::string_view kStoppedPrefix = "# stopped ";
constexpr std::string_view kProgramPrefix = "# program ";

// Run-log columns the figures use (positions in kRunLogHeader).
enum RunColumn : size_t { kRunT = 0, kRunXRef = 1, kRunYRef = 2, kRunThetaRef = 3, kRunX = 4, kRunY = 5,
                          kRunTheta = 6, kRunUlFf = 7, kRunUrFf = 8, kRunUl = 9, kRunUr = 10,
                          kRunCrossTrack = 11, kRunSolve = 12, kRunStatus = 13 };

// The run log's number columns a LogRow keeps, in the order they are checked.
struct RunNumber {
  double LogRow::*field;
  RunColumn column;
  const char* name;
};
constexpr RunNumber kRunNumbers[] = {
    {&LogRow::x, kRunX, "x"},           {&LogRow::y, kRunY, "y"},
    {&LogRow::theta, kRunTheta, "theta"}, {&LogRow::ul_ff, kRunUlFf, "ul_ff"},
    {&LogRow::ur_ff, kRunUrFf, "ur_ff"}, {&LogRow::ul_cmd, kRunUl, "ul"},
    {&LogRow::ur_cmd, kRunUr, "ur"},     {&LogRow::solve_ms, kRunSolve, "solve_ms"},
    {&LogRow::x_ref, kRunXRef, "x_ref"}, {&LogRow::y_ref, kRunYRef, "y_ref"},
    {&LogRow::theta_ref, kRunThetaRef, "theta_ref"}, {&LogRow::cross_track, kRunCrossTrack, "cross_track"}};

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

std::string shown(std::string_view s) {
  constexpr size_t kMax = 48;  // enough to recognise a line, short enough for one message
  std::string out(s.substr(0, kMax));
  // Binary bytes would garble the terminal: they are shown as '?'.
  for (char& c : out)
    if (const auto u = static_cast<unsigned char>(c); (u < 0x20 && c != '\t') || u >= 0x7F) c = '?';
  if (s.size() > kMax) out += "...";
  return "'" + out + "'";
}

void split(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

bool parse_number(std::string_view s, double& v) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc() && r.ptr == end;
}

// Lines with their numbers, read in large blocks (a 14-hour log is 10^6 lines); knows
// whether the line just read had its end of line.
class LineSource {
 public:
  explicit LineSource(const std::string& path) : in_(path, std::ios::binary) {
    if (!in_) throw InputError(path, "", "cannot open the log");
    in_.seekg(0, std::ios::end);
    size_ = static_cast<size_t>(std::max<std::streamoff>(0, in_.tellg()));
    in_.seekg(0, std::ios::beg);
  }
  size_t size() const { return size_; }  // bytes in the file
  bool next(std::string& line) {
    line.clear();
    while (true) {
      const char* begin = buffer_.data() + pos_;
      const char* nl = static_cast<const char*>(std::memchr(begin, '\n', end_ - pos_));
      if (nl) {
        line.append(begin, static_cast<size_t>(nl - begin));
        pos_ = static_cast<size_t>(nl - buffer_.data()) + 1;
        return finish(line, true);
      }
      line.append(begin, end_ - pos_);
      pos_ = end_ = 0;
      if (!refill()) return line.empty() ? false : finish(line, false);
    }
  }
  size_t number() const { return number_; }
  bool whole() const { return whole_; }

 private:
  static constexpr size_t kBlock = size_t{1} << 20;  // 1 MiB reads

  bool refill() {
    // No bigger than the file (of unknown size, a pipe: the whole block): zero-filling 1 MiB
    // per log cost short logs (the fuzzer's) twenty times their reading.
    const size_t block = size_ == 0 ? kBlock : std::min(size_, kBlock);
    buffer_.resize(block);
    in_.read(buffer_.data(), static_cast<std::streamsize>(block));
    end_ = static_cast<size_t>(in_.gcount());
    return end_ > 0;
  }
  bool finish(std::string& line, bool whole) {
    ++number_;
    whole_ = whole;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }

  std::ifstream in_;
  std::vector<char> buffer_ = std::vector<char>(1);
  size_t pos_ = 0, end_ = 0, size_ = 0;
  size_t number_ = 0;
  bool whole_ = true;
};

std::string at_line(size_t n) { return "line " + std::to_string(n); }

// Column layout of the log being read.
struct Columns {
  size_t count = 0;
  std::optional<size_t> ul_cmd, ur_cmd, mode;  // truth log, found by name
  std::optional<size_t> progress;              // run log's extra column, found by name
};

std::optional<OiMode> parse_mode(std::string_view w) {
  if (w == "off") return OiMode::Off;
  if (w == "passive") return OiMode::Passive;
  if (w == "safe") return OiMode::Safe;
  if (w == "full") return OiMode::Full;
  return std::nullopt;
}

class Reader {
 public:
  explicit Reader(const std::string& path) : source_(path) { log_.path = path; }

  Log read() {
    std::string line;
    if (!source_.next(line)) fail(1, "an empty file, not a kerf-run log or a kerf-sim truth log");
    if (starts_with(line, kRunLogMagicPrefix)) {
      if (line != kRunLogMagic)
        fail(1, "kerf-run log version " + line.substr(kRunLogMagicPrefix.size()) + " is not supported (this kerf reads 1)");
      log_.kind = LogKind::Run;
      if (!source_.next(line)) fail(source_.number(), "the run log ends before its column header");
    } else {
      log_.kind = LogKind::Truth;
    }
    read_header(line);
    read_rows();
    return std::move(log_);
  }

 private:
  [[noreturn]] void fail(size_t line, const std::string& reason) const {
    throw InputError(log_.path, at_line(line), reason);
  }

  void comment(const std::string& line) {
    const std::string_view s = line;
    if (starts_with(s, kStoppedPrefix)) {
      const std::string_view rest = s.substr(kStoppedPrefix.size());
      const size_t colon = rest.find(':');
      StopNote note;
      note.reason = std::string(rest.substr(0, colon));
      if (colon != std::string_view::npos) {
        std::string_view msg = rest.substr(colon + 1);
        while (!msg.empty() && msg.front() == ' ') msg.remove_prefix(1);
        note.message = std::string(msg);
      }
      log_.stops.push_back(std::move(note));
    } else if (starts_with(s, kProgramPrefix)) {
      const std::string_view rest = s.substr(kProgramPrefix.size());
      const size_t sha = rest.rfind(" sha256 ");
      log_.program_file = std::string(rest.substr(0, sha));
      if (sha != std::string_view::npos) log_.program_sha256 = std::string(rest.substr(sha + 8));
    }
  }

  // Skips the comments before the header (a run log's settings, a truth log's profile) and
  // checks the header against the kind the first line announced.
  void read_header(std::string line) {
    const size_t first = source_.number();
    std::string first_line = line;
    while (!line.empty() && line[0] == '#') {
      comment(line);
      if (!source_.next(line)) fail(source_.number(), "the log ends before its column header");
    }
    std::vector<std::string_view> names;
    split(line, names);
    columns_.count = names.size();
    if (log_.kind == LogKind::Run) {
      if (!starts_with(line, kRunLogHeader) || (line.size() > kRunLogHeader.size() && line[kRunLogHeader.size()] != ','))
        fail(source_.number(), "a kerf-run log needs the header " + std::string(kRunLogHeader) + ", not " + shown(line));
      for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == "progress") columns_.progress = i;
      return;
    }
    const bool truth = starts_with(line, kTruthLogHeader) &&
                       (line.size() == kTruthLogHeader.size() || line[kTruthLogHeader.size()] == ',');
    if (!truth) {
      std::string looks = describe_foreign(first_line);
      if (looks.empty() && first != source_.number()) looks = describe_foreign(line);
      const std::string what = looks.empty() ? "a CSV file with the header " + shown(line) : looks;
      fail(source_.number(), "not a kerf-run log or a kerf-sim truth log: " + what);
    }
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "ul_cmd") columns_.ul_cmd = i;
      if (names[i] == "ur_cmd") columns_.ur_cmd = i;
      if (names[i] == "mode") columns_.mode = i;
    }
  }

  double number(size_t col, bool allow_nan, const char* name) const {
    double v = 0.0;
    if (!parse_number(fields_[col], v) || std::isinf(v) || (!allow_nan && std::isnan(v)))
      fail(source_.number(), std::string("'") + name + "' is not a " + (allow_nan ? "number" : "finite number") +
                                 ": " + shown(fields_[col]));
    return v;
  }

  LogRow run_row() const {
    LogRow r;
    for (const RunNumber& c : kRunNumbers) r.*c.field = number(c.column, true, c.name);
    if (columns_.progress) r.progress = number(*columns_.progress, true, "progress");
    const auto status = parse_status(fields_[kRunStatus]);
    if (!status) fail(source_.number(), "unknown status " + shown(fields_[kRunStatus]));
    r.status = *status;
    return r;
  }

  LogRow truth_row() const {
    LogRow r;
    r.x = number(1, false, "x");
    r.y = number(2, false, "y");
    r.theta = number(3, false, "theta");
    r.ul_actual = number(4, false, "ul");
    r.ur_actual = number(5, false, "ur");
    if (columns_.ul_cmd) r.ul_cmd = number(*columns_.ul_cmd, false, "ul_cmd");
    if (columns_.ur_cmd) r.ur_cmd = number(*columns_.ur_cmd, false, "ur_cmd");
    if (columns_.mode) {
      const auto m = parse_mode(fields_[*columns_.mode]);
      if (!m) fail(source_.number(), "unknown mode " + shown(fields_[*columns_.mode]));
      r.mode = *m;
    }
    return r;
  }

  void read_rows() {
    constexpr size_t kShortestRow = 40;  // bytes: a guess that errs towards reserving too much
    log_.rows.reserve(source_.size() / kShortestRow + 1);
    std::string line;
    double last_t = -std::numeric_limits<double>::infinity();
    while (source_.next(line)) {
      if (!source_.whole()) {
        log_.warnings.push_back(log_.path + ": " + at_line(source_.number()) +
                                ": the last line is cut off (no end of line), dropped: the log was read up to line " +
                                std::to_string(source_.number() - 1));
        return;
      }
      if (line.empty()) continue;
      if (line[0] == '#') {
        comment(line);
        continue;
      }
      // A row cut off by a crash, then the comment kerf-run --resume appends to the same file.
      if (const size_t glued = line.find("# "); glued != std::string::npos) {
        log_.warnings.push_back(log_.path + ": " + at_line(source_.number()) +
                                ": a row cut off (a crash before a resumed run), skipped");
        comment(line.substr(glued));
        continue;
      }
      split(line, fields_);
      if (fields_.size() != columns_.count)
        fail(source_.number(), std::to_string(fields_.size()) + " fields, the header has " +
                                   std::to_string(columns_.count));
      const double t = number(0, false, "t");
      if (t < last_t) fail(source_.number(), "t runs backwards (" + std::to_string(t) + " s after " + std::to_string(last_t) + " s)");
      last_t = t;
      LogRow r = log_.kind == LogKind::Run ? run_row() : truth_row();
      r.t = t;
      log_.rows.push_back(r);
    }
  }

  LineSource source_;
  Log log_;
  Columns columns_;
  std::vector<std::string_view> fields_;
};

}  // namespace

const char* status_name(RunStatus status) { return kStatusNames[static_cast<size_t>(status)]; }

std::optional<RunStatus> parse_status(std::string_view word) {
  for (size_t i = 0; i < kRunStatusCount; ++i)
    if (word == kStatusNames[i]) return static_cast<RunStatus>(i);
  return std::nullopt;
}

const char* mode_name(OiMode mode) {
  constexpr const char* kModeNames[] = {"off", "passive", "safe", "full"};  // OiMode's order
  return kModeNames[static_cast<size_t>(mode)];
}

bool is_stop(RunStatus status) { return static_cast<size_t>(status) >= static_cast<size_t>(RunStatus::Done); }

std::string describe_foreign(std::string_view first) {
  while (!first.empty() && (first.front() == ' ' || first.front() == '\t')) first.remove_prefix(1);
  if (first.empty()) return "";
  if (starts_with(first, "# kerf-trajectory") || starts_with(first, "t,x,y,theta,v,kappa"))
    return "a kerf trajectory, not a log (a trajectory is the plan, the first argument)";
  if (first.front() == '{') {
    if (first.find("kerf-plan") != std::string_view::npos) return "a kerf plan summary (S.plan.json), not a log";
    return "a JSON file, not a log";
  }
  if (first.front() == '<') return "an SVG or XML file, not a log";
  if (first.front() == '%' || first.front() == '(' || starts_with(first, "G") || starts_with(first, "N"))
    return "G-code, not a log";
  if (first == "0" || first == "999") return "a DXF drawing, not a log";
  if (starts_with(first, "solid") || starts_with(first, "ply") || starts_with(first, "OFF"))
    return "a mesh, not a log";
  for (const char c : first)
    if (static_cast<unsigned char>(c) < 0x09) return "a binary file, not a log";
  return "";
}

Log read_log(const std::string& path) { return Reader(path).read(); }

}  // namespace kerf::formats
