#include "tests/fuzz/child_report.hpp"

#include <sanitizer/common_interface_defs.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

namespace kerf::fuzz {
namespace {

namespace fs = std::filesystem;

// The signals whose default action ends the child, and which print its stack first.
constexpr int kDeathSignals[] = {SIGABRT, SIGXCPU, SIGILL, SIGFPE, SIGTRAP};

// Each death signal is blocked while any of them is handled (prepare_child): a second one in
// the handler, such as the CPU timer's SIGXCPU while an abort's stack is symbolized, would run
// the handler again inside the symbolizer and wait forever on its lock. Set by a replay of
// fuzz_mesh's corpus (2026-12-24): 12 of its 2208 inputs, each an assimp abort with the timer
// firing while the first handler started llvm-symbolizer, each ended only by the wall limit,
// and 90 s of the replay's 190 s went to them.
extern "C" void print_stack_and_die(int signal) {
  __sanitizer_print_stack_trace();
  for (const int s : kDeathSignals) ::signal(s, SIG_DFL);
  ::raise(signal);  // delivered, now with its default action, when the handler returns
}

extern "C" void no_death_callback() {}

bool inside(const fs::path& path, const fs::path& dir) {
  const auto [d, p] = std::mismatch(dir.begin(), dir.end(), path.begin(), path.end());
  return d == dir.end();
}

// kerf's code: a source file of the repository outside this harness (tests/fuzz/).
bool kerf_source(const std::string& file, const std::string& source_dir) {
  std::error_code ec;
  const fs::path path = fs::weakly_canonical(file, ec);
  if (ec) return false;
  const fs::path root = fs::weakly_canonical(source_dir, ec);
  return !ec && inside(path, root) && !inside(path, root / "tests" / "fuzz");
}

// A frame of a sanitizer's stack: "    #12 0x55f8 in f() /path/file.cpp:10:4".
bool is_frame(std::string_view line) {
  const std::size_t hash = line.find_first_not_of(" \t");
  if (hash == std::string_view::npos || hash == 0 || line[hash] != '#') return false;
  std::size_t i = hash + 1;
  while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
  return i > hash + 1 && i < line.size() && line[i] == ' ';
}

// Drops a trailing ":digits" from s; false when s has none.
bool drop_number(std::string_view& s) {
  const std::size_t colon = s.rfind(':');
  if (colon == std::string_view::npos || colon + 1 == s.size()) return false;
  for (const char c : s.substr(colon + 1))
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  s = s.substr(0, colon);
  return true;
}

// The source file of a frame that ends in "/file:line" or "/file:line:column", or empty.
std::string_view frame_file(std::string_view line) {
  const std::size_t space = line.find_last_of(" \t");
  std::string_view file = line.substr(space == std::string_view::npos ? 0 : space + 1);
  const std::size_t slash = file.find('/');
  if (slash == std::string_view::npos) return {};
  file = file.substr(slash);
  if (!drop_number(file)) return {};
  std::string_view without_column = file;
  if (drop_number(without_column)) file = without_column;
  return file;
}

// The owner of the first frame that is code in a sanitizer report. Plain string scanning:
// std::regex took seconds on a child's report of deep template frames in this sanitized
// build (a fuzz_mesh run of 2026-12-23 timed out inside regex_match), so the harness's own
// parsing counted against libFuzzer's 10 s timeout.
Owner first_owner(const std::string& report, const std::string& source_dir) {
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);) {
    if (!is_frame(line)) continue;
    if (line.find("libassimp") != std::string::npos) return Owner::Assimp;
    const std::string_view file = frame_file(line);
    if (!file.empty() && kerf_source(std::string(file), source_dir)) return Owner::Kerf;
  }
  return Owner::Unknown;
}

// Whether the frame the signal interrupted, the first below print_stack_and_die and the C
// library's signal frame, waits on a lock of the sanitizer runtime
// ("__sanitizer::StackDepotBase<...>::lock", "__sanitizer::SpinMutex::LockSlow").
bool stopped_in_runtime_lock(const std::string& report) {
  std::istringstream lines(report);
  bool below_handler = false;
  for (std::string line; std::getline(lines, line);) {
    if (!is_frame(line)) continue;
    if (!below_handler) {
      below_handler = line.find("print_stack_and_die") != std::string::npos;
      continue;
    }
    if (line.find("libc.so") != std::string::npos) continue;
    return line.find(" in __sanitizer::") != std::string::npos &&
           (line.find("::lock(") != std::string::npos || line.find("Lock") != std::string::npos);
  }
  return false;
}

struct Symbolizer {
  pid_t pid;
  bool running;  // false: ended, not yet reaped
};

// This process's children that are llvm-symbolizer.
std::vector<Symbolizer> symbolizers() {
  std::vector<Symbolizer> found;
  std::error_code ec;
  for (const auto& task : fs::directory_iterator("/proc/self/task", ec)) {
    std::ifstream children(task.path() / "children");
    for (pid_t pid = 0; children >> pid;) {
      std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
      std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
      std::string name, field, state;
      stat >> field >> field >> state;  // pid, (comm), state
      if (std::getline(comm, name) && name.rfind("llvm-symbolizer", 0) == 0)
        found.push_back({pid, state != "Z"});
    }
  }
  return found;
}

// The one running symbolizer, or -1.
pid_t running_symbolizer() {
  pid_t one = -1;
  int running = 0;
  for (const Symbolizer& s : symbolizers())
    if (s.running) one = (++running == 1) ? s.pid : -1;
  return one;
}

// What the symbolizer says of symbolizers() ("in symbolizers() .../child_report.cpp:N").
std::string where_symbolizers_is() {
  char where[1024] = "";
  // The sanitizer takes the pc for a return address and looks up the byte before it.
  __sanitizer_symbolize_pc(reinterpret_cast<char*>(&symbolizers) + 1, "%F %L", where, sizeof where);
  return where;
}

}  // namespace

void ChildReports::share_symbolizer() {
  (void)where_symbolizers_is();  // the first question starts it
  symbolizer_ = running_symbolizer();
  sharing_ = symbolizer_ > 0;  // else none started, or not one to tell: children start their own
}

void ChildReports::resync_symbolizer() {
  if (!sharing_) return;
  // Asked only while it runs: a question to a dead one starts another.
  const bool answers = running_symbolizer() == symbolizer_ &&
                       where_symbolizers_is().find("symbolizers") != std::string::npos;
  if (answers && running_symbolizer() == symbolizer_) return;  // and the question started none
  // Not restarted here: compiler-rt lets a process start its symbolizer five times in all
  // (kMaxTimesRestarted, sanitizer_symbolizer_libcdep.cpp), then symbolizes nothing more,
  // and a child inherits the parent's count. A planted test that killed the shared one six
  // times, restarting it each time, used them up: the next child's abort in kerf's code
  // left no stack and passed as assimp's. So the parent stops sharing; each child from here
  // on starts its own, at the second or third start of its count.
  const std::vector<Symbolizer> all = symbolizers();
  for (const Symbolizer& s : all) ::kill(s.pid, SIGKILL);
  for (const Symbolizer& s : all) {
    int status = 0;
    ::waitpid(s.pid, &status, 0);
  }
  sharing_ = false;
}

ChildReports::ChildReports() {
  std::string pattern = (fs::temp_directory_path() / "kerf-fuzz-child.XXXXXX").string();
  if (::mkdtemp(pattern.data()) != nullptr) dir_ = pattern;
}

ChildReports::~ChildReports() {
  std::error_code ec;
  if (!dir_.empty()) fs::remove_all(dir_, ec);
}

void ChildReports::prepare_child() const {
  if (!dir_.empty()) __sanitizer_set_report_path((dir_ + "/report").c_str());
  __sanitizer_set_death_callback(no_death_callback);
  struct sigaction print{};
  print.sa_handler = print_stack_and_die;
  print.sa_flags = SA_RESTART;
  sigemptyset(&print.sa_mask);
  for (const int s : kDeathSignals) sigaddset(&print.sa_mask, s);
  for (const int s : kDeathSignals) ::sigaction(s, &print, nullptr);
  for (int s : {SIGINT, SIGTERM, SIGALRM, SIGUSR1, SIGUSR2, SIGXFSZ}) ::signal(s, SIG_DFL);
}

ChildReport ChildReports::take() const {
  ChildReport r;
  if (dir_.empty()) return r;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    r.text += text.str();
    fs::remove(entry.path(), ec);
  }
  r.owner = first_owner(r.text, KERF_SOURCE_DIR);
  r.in_runtime_lock = stopped_in_runtime_lock(r.text);
  return r;
}

}  // namespace kerf::fuzz
