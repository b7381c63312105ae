// Stale temporary files: what a killed writer leaves (".NAME.tmp-PID-N") is removed by the
// next process writing into the folder, once its PID is gone and the file is old; nothing else
// is touched (formats/atomic_file.hpp).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "formats/atomic_file.hpp"

namespace kerf::formats {
namespace {

namespace fs = std::filesystem;

// A PID that no longer runs: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

class StaleTemporaries : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kerf-stale-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A file in the folder, last changed `age` ago.
  fs::path make(const std::string& name, std::chrono::seconds age) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << "partial";
    fs::last_write_time(p, fs::file_time_type::clock::now() - age);
    return p;
  }

  fs::path dir_;
};

const std::chrono::seconds kOld = kStaleTemporaryAge + std::chrono::seconds(5);
const std::chrono::seconds kFresh{0};

TEST(TemporaryOwner, ReadsThePidFromTheTemporaryName) {
  EXPECT_EQ(temporary_owner(".square.traj.csv.tmp-4242-7"), 4242);
  EXPECT_EQ(temporary_owner(".a.tmp-1-0"), 1);
  EXPECT_FALSE(temporary_owner("square.traj.csv.tmp-4242-7"));  // not hidden
  EXPECT_FALSE(temporary_owner(".square.tmp-42"));              // no counter
  EXPECT_FALSE(temporary_owner(".square.tmp-x-1"));
  EXPECT_FALSE(temporary_owner(".square.tmp-42-1b"));
  EXPECT_FALSE(temporary_owner(".tmp-42-1"));                   // no target name
  EXPECT_FALSE(temporary_owner(".square.tmp-0-1"));
  EXPECT_FALSE(temporary_owner(".square.tmp-99999999999999999999-1"));
  EXPECT_FALSE(temporary_owner(".square.svg"));
}

TEST_F(StaleTemporaries, RemovesOnlyOldFilesOfWritersThatAreGone) {
  const std::string dead = std::to_string(dead_pid());
  const fs::path stale = make(".square.svg.tmp-" + dead + "-3", kOld);
  const fs::path recent = make(".square.gcode.tmp-" + dead + "-4", kFresh);           // may still be written
  const fs::path alive = make(".square.json.tmp-" + std::to_string(::getppid()) + "-1", kOld);
  const fs::path mine = make(".square.pdf.tmp-" + std::to_string(::getpid()) + "-2", kOld);
  const fs::path other = make(".square.svg.swp", kOld);
  const fs::path output = make("square.svg", kOld);
  EXPECT_EQ(remove_stale_temporaries(dir_.string()), 1);
  EXPECT_FALSE(fs::exists(stale));
  for (const auto& kept : {recent, alive, mine, other, output}) EXPECT_TRUE(fs::exists(kept)) << kept;
}

TEST_F(StaleTemporaries, TheFirstWriteIntoAFolderRemovesThem) {
  const fs::path stale = make(".plan.json.tmp-" + std::to_string(dead_pid()) + "-0", kOld);
  write_file_atomically((dir_ / "plan.json").string(), "{}\n");
  EXPECT_FALSE(fs::exists(stale));
  std::ifstream in(dir_ / "plan.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "{}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

// A file made in pieces (the trajectory writer's way) is the pieces in order; a writer that
// throws part way leaves the old file as it was and no temporary behind.
TEST_F(StaleTemporaries, PiecesAreWrittenInOrderAndAFailedWriterTouchesNothing) {
  const std::string path = (dir_ / "traj.csv").string();
  {
    PendingFile file(path);
    for (int i = 0; i < 3; ++i) file.write("piece " + std::to_string(i) + "\n");
    file.commit();
  }
  auto text = [&] {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(text(), "piece 0\npiece 1\npiece 2\n");
  EXPECT_THROW(
      {
        PendingFile file(path);
        file.write("half a file");
        throw std::invalid_argument("a row that cannot be written");
      },
      std::invalid_argument);
  EXPECT_EQ(text(), "piece 0\npiece 1\npiece 2\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

// A pending file is in place only once committed: dropped before, complete or not, it leaves
// the target as it was and no temporary; committed, it replaces the target whole.
TEST_F(StaleTemporaries, APendingFileIsInPlaceOnlyOnceCommitted) {
  const std::string path = (dir_ / "plan.gcode").string();
  std::ofstream(path) << "old";
  auto text = [&] {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  auto entries = [&] { return std::distance(fs::directory_iterator(dir_), fs::directory_iterator()); };
  {
    PendingFile f(path);
    f.write("new");
    EXPECT_EQ(entries(), 2);  // the target and the temporary
  }
  {
    PendingFile f(path);
    f.write("new");
    f.finish();  // whole on disk, still not in place
    EXPECT_THROW(f.write("more"), WriteError);
  }
  EXPECT_EQ(text(), "old");
  EXPECT_EQ(entries(), 1);
  PendingFile f(path);
  f.write("new ");
  f.write("file");
  f.commit();
  EXPECT_EQ(text(), "new file");
  EXPECT_EQ(entries(), 1);
}

TEST_F(StaleTemporaries, AMissingFolderIsNoError) {
  EXPECT_EQ(remove_stale_temporaries((dir_ / "absent").string()), 0);
}

}  // namespace
}  // namespace kerf::formats
