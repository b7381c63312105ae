#include "tests/fuzz/child_report.hpp"

#include <sanitizer/common_interface_defs.h>
#include <signal.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace kerf::fuzz {
namespace {

namespace fs = std::filesystem;

extern "C" void print_stack_and_die(int signal) {
  __sanitizer_print_stack_trace();
  ::signal(signal, SIG_DFL);
  ::raise(signal);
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

// The owner of the first frame that is code in a sanitizer report.
Owner first_owner(const std::string& report, const std::string& source_dir) {
  static const std::regex frame(R"(^\s+#[0-9]+ .*)");
  static const std::regex location(R"((/\S*):[0-9]+(:[0-9]+)?$)");
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);) {
    if (!std::regex_match(line, frame)) continue;
    if (line.find("libassimp") != std::string::npos) return Owner::Assimp;
    std::smatch m;
    if (std::regex_search(line, m, location) && kerf_source(m[1].str(), source_dir)) return Owner::Kerf;
  }
  return Owner::Unknown;
}

}  // namespace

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
  for (int s : {SIGABRT, SIGXCPU, SIGILL, SIGFPE, SIGTRAP}) ::signal(s, print_stack_and_die);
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
  return r;
}

}  // namespace kerf::fuzz
