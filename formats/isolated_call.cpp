#include "formats/isolated_call.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>

namespace kerf::formats {
namespace {

// Exit codes the child uses to say how it ended (anything else is Failed).
constexpr int kExitDone = 0;
constexpr int kExitOutOfMemory = 86;
constexpr int kExitWriteFailed = 87;
constexpr int kExitThrew = 88;

// The process's current address-space size, from /proc/self/statm (pages).
size_t address_space_bytes() {
  std::ifstream statm("/proc/self/statm");
  size_t pages = 0;
  statm >> pages;
  return pages * static_cast<size_t>(::sysconf(_SC_PAGESIZE));
}

void set_limit(int resource, rlim_t value) {
  rlimit current{};
  if (::getrlimit(resource, &current) != 0) return;
  // Only ever lowers: the parent's own limit (kerf plan --max-memory) still holds in the child.
  if (current.rlim_cur != RLIM_INFINITY && value > current.rlim_cur) value = current.rlim_cur;
  rlimit wanted{value, current.rlim_max};
  (void)::setrlimit(resource, &wanted);
}

bool write_all(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// The last non-empty line the child printed on stderr (assimp's "ai_assert failure in ..."),
// at most kMaxDiagnostic characters.
std::string last_line(int fd) {
  constexpr size_t kMaxDiagnostic = 200;
  std::string text;
  char buf[4096];
  ssize_t n;
  while ((n = ::pread(fd, buf, sizeof buf, static_cast<off_t>(text.size()))) > 0) text.append(buf, static_cast<size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::string line = text.substr(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);
  for (char& c : line)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) c = '?';
  return line.substr(0, kMaxDiagnostic);
}

[[noreturn]] void child_main(int fd, int err_fd, const ChildLimits& limits, size_t base_bytes,
                             const std::function<std::string()>& work) {
  // What the library prints goes to the parent's message, not to the user's terminal.
  if (err_fd >= 0) ::dup2(err_fd, STDERR_FILENO);
  // Only our pipe stays open: a sibling child (kerf plan -j) holding another reader's pipe
  // would keep that reader from seeing end of file.
  if (fd > 3) ::close_range(3, static_cast<unsigned>(fd) - 1, 0);
  ::close_range(static_cast<unsigned>(fd) + 1, ~0U, 0);  // err_fd too: stderr is its copy
  set_limit(RLIMIT_CORE, 0);  // a crash here is expected; no core file in the user's folder
  set_limit(RLIMIT_CPU, static_cast<rlim_t>(std::ceil(limits.cpu_seconds)));
  if (limits.memory_bytes > 0) set_limit(RLIMIT_AS, static_cast<rlim_t>(base_bytes + limits.memory_bytes));
  int code = kExitDone;
  try {
    if (!write_all(fd, work())) code = kExitWriteFailed;
  } catch (const std::bad_alloc&) {
    code = kExitOutOfMemory;
  } catch (...) {
    code = kExitThrew;
  }
  ::close(fd);
  ::_exit(code);  // no atexit handlers or static destructors of the parent's copy
}

ChildResult failed(const std::string& what) {
  ChildResult r;
  r.detail = what + ": " + std::strerror(errno);
  return r;
}

ChildResult classify(int wstatus, std::string output) {
  ChildResult r;
  if (WIFEXITED(wstatus)) {
    switch (WEXITSTATUS(wstatus)) {
      case kExitDone: r.status = ChildStatus::Done; r.output = std::move(output); break;
      case kExitOutOfMemory: r.status = ChildStatus::OutOfMemory; break;
      case kExitWriteFailed: r.detail = "it could not send its result back"; break;
      case kExitThrew: r.detail = "it threw an unexpected exception"; break;
      default: r.detail = "it exited with status " + std::to_string(WEXITSTATUS(wstatus));
    }
    return r;
  }
  if (WIFSIGNALED(wstatus)) {
    r.signal = WTERMSIG(wstatus);
    // SIGXCPU at the soft CPU limit, SIGKILL at the hard one.
    if (r.signal == SIGXCPU || r.signal == SIGKILL) r.status = ChildStatus::CpuLimit;
    else if (r.signal == SIGABRT) r.status = ChildStatus::Aborted;
    else r.status = ChildStatus::Crashed;
    return r;
  }
  r.detail = "it ended in an unknown way";
  return r;
}

}  // namespace

std::string describe_signal(int signal) {
  const char* name = sigabbrev_np(signal);
  std::string text = strsignal(signal);
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text + " (SIG" + (name ? name : std::to_string(signal).c_str()) + ")";
}

ChildResult run_isolated(const ChildLimits& limits, const std::function<std::string()>& work) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return failed("pipe");
  const int err_fd = ::memfd_create("kerf-child-stderr", MFD_CLOEXEC);
  const size_t base = address_space_bytes();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const ChildResult r = failed("fork");
    ::close(fds[0]);
    ::close(fds[1]);
    if (err_fd >= 0) ::close(err_fd);
    return r;
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], err_fd, limits, base, work);
  }
  ::close(fds[1]);

  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(limits.wall_seconds);
  std::string output;
  bool timed_out = false;
  char buf[1 << 16];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child closed its end or died
    output.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  ChildResult r = classify(wstatus, std::move(output));
  if (timed_out) r = ChildResult{ChildStatus::TimedOut, {}, 0, {}, {}};
  if (err_fd >= 0) {
    r.diagnostic = last_line(err_fd);
    ::close(err_fd);
  }
  return r;
}

}  // namespace kerf::formats
