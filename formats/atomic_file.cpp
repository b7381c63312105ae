#include "formats/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <string_view>

namespace kerf::formats {
namespace {
namespace fs = std::filesystem;

constexpr std::string_view kTemporaryTag = ".tmp-";

std::string errno_text() { return std::strerror(errno); }

bool is_number(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

bool process_is_gone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

// Sweeps each folder once per process: kerf plan writes many files into one folder, and a
// scan per file would grow with the square of the folder's size.
void sweep_once(const fs::path& dir) {
  static std::mutex mutex;
  static std::set<std::string> swept;
  std::error_code ec;
  fs::path key = fs::weakly_canonical(dir, ec);
  if (ec) key = dir;
  {
    const std::lock_guard lock(mutex);
    if (!swept.insert(key.string()).second) return;
  }
  remove_stale_temporaries(dir.string());
}
}  // namespace

std::optional<pid_t> temporary_owner(const std::string& filename) {
  // ".NAME.tmp-PID-N"
  const std::string_view name(filename);
  const size_t tag = name.rfind(kTemporaryTag);
  if (name.size() < 2 || name.front() != '.' || tag == std::string_view::npos || tag < 2) return std::nullopt;
  const std::string_view rest = name.substr(tag + kTemporaryTag.size());
  const size_t dash = rest.find('-');
  if (dash == std::string_view::npos || !is_number(rest.substr(0, dash)) || !is_number(rest.substr(dash + 1)))
    return std::nullopt;
  pid_t pid = 0;
  const auto [end, err] = std::from_chars(rest.data(), rest.data() + dash, pid);
  if (err != std::errc() || end != rest.data() + dash || pid <= 0) return std::nullopt;
  return pid;
}

int remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  int removed = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const auto owner = temporary_owner(it->path().filename().string());
    std::error_code entry_ec;  // one entry's trouble leaves the rest of the scan going
    if (!owner || *owner == ::getpid() || !it->is_regular_file(entry_ec) || !process_is_gone(*owner)) continue;
    const auto changed = it->last_write_time(entry_ec);
    if (entry_ec || now - changed < kStaleTemporaryAge) continue;
    if (fs::remove(it->path(), entry_ec)) ++removed;
  }
  return removed;
}

WriteError::WriteError(std::string file, std::string reason)
    : std::runtime_error(file + ": " + reason), file_(std::move(file)), reason_(std::move(reason)) {}

PendingFile::PendingFile(const std::string& path) : path_(path) {
  const fs::path target(path);
  if (target.filename().empty()) throw WriteError(path, "not a file name");
  dir_ = target.has_parent_path() ? target.parent_path().string() : std::string(".");
  sweep_once(dir_);
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    std::string name = ".";
    name.append(target.filename().string()).append(kTemporaryTag).append(std::to_string(::getpid()));
    name.append("-").append(std::to_string(counter++));
    tmp_ = (fs::path(dir_) / name).string();
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST)
      throw WriteError(path, "cannot create a temporary file in " + dir_ + ": " + errno_text());
  }
  if (fd_ < 0) throw WriteError(path, "cannot find a free temporary name in " + dir_);
}

PendingFile::~PendingFile() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  ::unlink(tmp_.c_str());
}

void PendingFile::write(std::string_view bytes) {
  if (fd_ < 0) throw WriteError(path_, "written after it was finished");
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      give_up("cannot write");
    }
    done += static_cast<size_t>(n);
  }
}

void PendingFile::finish() {
  if (fd_ < 0) return;
  if (::fsync(fd_) != 0) give_up("cannot sync");
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) give_up("cannot close");
}

void PendingFile::commit() {
  commit_unsynced();
  sync_folder(dir_);
}

void PendingFile::commit_unsynced() {
  finish();
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) give_up("cannot rename the temporary file into place");
  committed_ = true;
}

void sync_folder(const std::string& folder) {
  const int dfd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

void PendingFile::give_up(const std::string& what) {
  throw WriteError(path_, what + ": " + errno_text());  // the destructor removes the temporary
}

void write_file_atomically(const std::string& path, const std::string& content) {
  PendingFile file(path);
  file.write(content);
  file.commit();
}

}  // namespace kerf::formats
