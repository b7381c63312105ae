// Nothing lost: `kerf plan` killed with SIGKILL at random moments, 100 times, never leaves a
// truncated or clobbered output. Every output afterwards is either the old file, untouched, or
// a complete new one (each file is written under a temporary name and renamed), and the
// temporary files the kills left behind are gone after the next clean run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "formats/atomic_file.hpp"

namespace kerf::test {
namespace {

namespace fs = std::filesystem;

// The count of kills.
constexpr int kKills = 100;
// Fixed, so a failure reproduces.
constexpr unsigned kSeed = 12;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The hidden temporary files a killed writer left (".NAME.tmp-PID-N").
std::vector<fs::path> temporaries(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const auto& f : fs::directory_iterator(dir))
    if (formats::temporary_owner(f.path().filename().string())) found.push_back(f.path());
  return found;
}

std::map<std::string, std::string> outputs(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& f : fs::directory_iterator(dir))
    if (f.path().filename().string().front() != '.') files[f.path().filename().string()] = slurp(f.path());
  return files;
}

pid_t start_plan(const fs::path& out, const std::string& rmin) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(KERF_SOURCE_DIR) != 0) ::_exit(127);
    const std::string o = out.string();
    ::execl(KERF_EXE, KERF_EXE, "plan", "samples/square.svg", "samples/keyhole.svg", "-o", o.c_str(), "--rmin",
            rmin.c_str(), "--formats", "traj,gcode,json,svg", "-q", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// A complete run into `dir` with `rmin`; returns its wall time.
std::chrono::milliseconds full_run(const fs::path& dir, const std::string& rmin) {
  fs::create_directories(dir);
  const auto start = std::chrono::steady_clock::now();
  const int status = wait_for(start_plan(dir, rmin));
  EXPECT_TRUE(WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 3)) << status;
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
}

TEST(NothingLost, SigkillAtRandomMomentsLeavesOldOrCompleteFiles) {
  const fs::path root = fs::temp_directory_path() / ("kerf-kill-" + std::to_string(::getpid()));
  fs::remove_all(root);
  // Old outputs (Rmin 100) and new ones (Rmin 90) differ, so a mix of them is seen.
  full_run(root / "old", "100");
  const auto run_ms = full_run(root / "new", "90");
  const auto old_files = outputs(root / "old");
  const auto new_files = outputs(root / "new");
  ASSERT_EQ(old_files.size(), 8u);
  ASSERT_EQ(new_files.size(), old_files.size());
  for (const auto& [name, bytes] : old_files) ASSERT_NE(bytes, new_files.at(name)) << name;

  std::mt19937 rng(kSeed);
  std::uniform_int_distribution<long> when(0, std::max<long>(1, static_cast<long>(run_ms.count())));
  int old_seen = 0, new_seen = 0;
  const fs::path work = root / "work", leftovers = root / "leftovers";
  fs::create_directories(leftovers);
  for (int k = 0; k < kKills; ++k) {
    // Keep what the last kill left behind, for the clean run below.
    if (fs::exists(work))
      for (const auto& t : temporaries(work)) fs::rename(t, leftovers / t.filename());
    fs::remove_all(work);
    fs::copy(root / "old", work);
    const pid_t pid = start_plan(work, "90");
    std::this_thread::sleep_for(std::chrono::milliseconds(when(rng)));
    ::kill(pid, SIGKILL);
    wait_for(pid);
    const auto now = outputs(work);
    ASSERT_EQ(now.size(), old_files.size()) << "kill " << k;
    for (const auto& [name, bytes] : now) {
      const bool is_old = bytes == old_files.at(name), is_new = bytes == new_files.at(name);
      EXPECT_TRUE(is_old || is_new) << "kill " << k << ": " << name << " is neither the old nor a complete new file ("
                                    << bytes.size() << " bytes)";
      old_seen += is_old;
      new_seen += is_new;
    }
  }
  // The kills landed both before and after files were replaced.
  EXPECT_GT(old_seen, 0);
  EXPECT_GT(new_seen, 0);

  // Every temporary file the kills left, back in the folder and aged past the threshold (the
  // test does not wait that long): the next clean run into the folder removes them all.
  for (const auto& t : temporaries(work)) fs::rename(t, leftovers / t.filename());
  const auto left = temporaries(leftovers);
  for (const auto& t : left) {
    fs::rename(t, work / t.filename());
    fs::last_write_time(work / t.filename(), fs::file_time_type::clock::now() - 2 * formats::kStaleTemporaryAge);
  }
  RecordProperty("temporaries_left_by_kills", static_cast<int>(left.size()));
  full_run(work, "90");
  EXPECT_TRUE(temporaries(work).empty()) << temporaries(work).size() << " of " << left.size() << " remain";
  EXPECT_EQ(outputs(work), new_files);
  fs::remove_all(root);
}

// kerf plan out/square.svg -o out would write its report over its input: refused, and the
// input is untouched.
TEST(NothingLost, AnInputThatIsAlsoAnOutputIsRefused) {
  const fs::path dir = fs::temp_directory_path() / ("kerf-clobber-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path input = dir / "square.svg";
  fs::copy_file(fs::path(KERF_SOURCE_DIR) / "samples" / "square.svg", input);
  const std::string before = slurp(input);
  const std::string command = std::string(KERF_EXE) + " plan " + input.string() + " -o " + dir.string() + " 2>&1";
  FILE* p = ::popen(command.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[512];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = ::pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << out;
  EXPECT_EQ(out, "kerf plan: " + input.string() + " is also an output (" + input.string() +
                     "): choose another output folder\n");
  EXPECT_EQ(slurp(input), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kerf::test
