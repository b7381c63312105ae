// Writes a whole file under a temporary name in the target's folder, syncs it, then renames
// it into place: readers see the old file or the new one, never part of one.
//
// A writer killed mid-write (SIGKILL, power loss) leaves its temporary file, a hidden
// ".NAME.tmp-PID-N" beside the target. The first write of a process into a folder removes
// such leftovers: those whose PID no longer runs and that have not changed for
// kStaleTemporaryAge (a live writer on another machine sharing the folder keeps touching its
// file). It does NOT remove anything else, nor leftovers in folders it does not write to.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace kerf::formats {

// Writing failed (cannot create, write or rename); the target is left as it was.
class WriteError : public std::runtime_error {
 public:
  WriteError(std::string file, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, reason_;
};

// A file made whole under a temporary name beside its target, and put in place only by
// commit(): several files can be made side by side and then all renamed once every one is
// complete, so that a failure in any leaves every target as it was. Destroyed before
// commit(), it removes its temporary. One thread at a time per object.
class PendingFile {
 public:
  explicit PendingFile(const std::string& path);  // creates the temporary; throws WriteError
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  void write(std::string_view bytes);  // throws WriteError
  void finish();                       // syncs and closes: complete on disk, not yet in place
  void commit();                       // finish(), renames it over the target, syncs the folder
  // As commit(), but the folder's sync is left to the caller (sync_folder): files put in
  // place together in one folder need it once, not once each.
  void commit_unsynced();
  const std::string& path() const { return path_; }
  const std::string& folder() const { return dir_; }

 private:
  [[noreturn]] void give_up(const std::string& what);
  std::string path_, tmp_, dir_;
  int fd_ = -1;
  bool committed_ = false;
};

// Makes the renames into `folder` durable; errors are ignored (the files are complete either way).
void sync_folder(const std::string& folder);

// Throws WriteError (the target untouched) when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

// How long a dead writer's temporary file must have stayed unchanged before it is removed:
// a file written to in the last seconds may belong to a live writer whose PID this process
// cannot see (another machine or PID namespace on a shared folder). Pinned by
// tests/bad/atomic_file_test.cpp.
inline constexpr std::chrono::seconds kStaleTemporaryAge{10};

// The PID in a temporary file's name (".NAME.tmp-PID-N"), or nothing for any other name.
std::optional<pid_t> temporary_owner(const std::string& filename);

// Removes the stale temporary files in `dir` (see above); returns how many. Never throws:
// a file that cannot be removed stays.
int remove_stale_temporaries(const std::string& dir);

}  // namespace kerf::formats
