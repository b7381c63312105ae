#include "tests/fuzz/reader_child.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <new>

namespace kerf::fuzz {
namespace {

using formats::ChildResult;
using formats::ChildStatus;
using Clock = std::chrono::steady_clock;

// Inputs one child reads before it is replaced: assimp leaks parts of a scene when an
// importer throws (tests/fuzz/lsan.supp), and 5000 inputs keep that far below the memory
// limit while a new child costs a fork per 5000 inputs.
constexpr size_t kInputsPerChild = 5000;
// The child's exit status when `work` runs out of memory (its bad_alloc).
constexpr int kExitOutOfMemory = 86;

bool write_all(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool send(int fd, const std::string& bytes) {
  const uint64_t size = bytes.size();
  return write_all(fd, &size, sizeof size) && write_all(fd, bytes.data(), bytes.size());
}

// Reads exactly `size` bytes; false at end of file, an error, or past `deadline` (then
// `timed_out`). No deadline in the child, which waits for its next input.
bool read_all(int fd, void* data, size_t size, const Clock::time_point* deadline, bool& timed_out) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    if (deadline != nullptr) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) {
        timed_out = true;
        return false;
      }
      pollfd pfd{fd, POLLIN, 0};
      const int ready = ::poll(&pfd, 1, static_cast<int>(left));
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) continue;
    }
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool receive(int fd, std::string& bytes, const Clock::time_point* deadline, bool& timed_out) {
  uint64_t size = 0;
  if (!read_all(fd, &size, sizeof size, deadline, timed_out)) return false;
  bytes.resize(size);
  return read_all(fd, bytes.data(), bytes.size(), deadline, timed_out);
}

double cpu_seconds_used() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void set_soft_limit(int resource, rlim_t value) {
  rlimit current{};
  if (::getrlimit(resource, &current) != 0) return;
  if (current.rlim_max != RLIM_INFINITY && value > current.rlim_max) value = current.rlim_max;
  const rlimit wanted{value, current.rlim_max};
  (void)::setrlimit(resource, &wanted);
}

// Waits for the child up to `seconds`; false if it is still running.
bool wait_for(pid_t pid, int& status, double seconds) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) return true;
    if (Clock::now() >= end) return false;
    ::usleep(10000);
  }
}

// The per-input CPU limit as a timer on the child's CPU clock, so that it can be a fraction
// of a second: RLIMIT_CPU counts whole seconds, and its rounding up gave each input between
// limits.cpu_seconds and one second more. At the timer the child gets SIGXCPU, as at
// RLIMIT_CPU, and prints where it was (child_report.hpp).
class CpuTimer {
 public:
  CpuTimer() {
    sigevent at{};
    at.sigev_notify = SIGEV_SIGNAL;
    at.sigev_signo = SIGXCPU;
    ok_ = ::timer_create(CLOCK_PROCESS_CPUTIME_ID, &at, &id_) == 0;
  }
  ~CpuTimer() {
    if (ok_) ::timer_delete(id_);
  }
  CpuTimer(const CpuTimer&) = delete;
  CpuTimer& operator=(const CpuTimer&) = delete;

  // Fires `seconds` of CPU time from now; 0 disarms.
  void arm(double seconds) {
    if (!ok_) return;
    itimerspec when{};
    when.it_value.tv_sec = static_cast<time_t>(seconds);
    when.it_value.tv_nsec = static_cast<long>((seconds - std::floor(seconds)) * 1e9);
    (void)::timer_settime(id_, 0, &when, nullptr);
  }

 private:
  timer_t id_{};
  bool ok_ = false;
};

size_t address_space_bytes() {
  std::ifstream statm("/proc/self/statm");
  size_t pages = 0;
  statm >> pages;
  return pages * static_cast<size_t>(::sysconf(_SC_PAGESIZE));
}

}  // namespace

ReaderChild::ReaderChild(Work work, Prepare prepare, const formats::ChildLimits& limits)
    : work_(std::move(work)), prepare_(std::move(prepare)), limits_(limits) {
  ::signal(SIGPIPE, SIG_IGN);  // a write to a child that just died fails instead
}

ReaderChild::~ReaderChild() {
  if (pid_ > 0) {
    ::close(to_child_);  // end of file: the child exits
    ::close(from_child_);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

void ReaderChild::child_main(int in, int out) const {
  const int null = ::open("/dev/null", O_WRONLY);  // assimp's own messages
  if (null >= 0) ::dup2(null, STDERR_FILENO);
  const rlimit no_core{0, 0};
  (void)::setrlimit(RLIMIT_CORE, &no_core);
  if (limits_.memory_bytes > 0) set_soft_limit(RLIMIT_AS, static_cast<rlim_t>(address_space_bytes() + limits_.memory_bytes));
  prepare_();
  CpuTimer timer;
  bool unused = false;
  for (std::string input; receive(in, input, nullptr, unused);) {
    // RLIMIT_CPU a second past the timer: the limit still holds should the timer fail.
    set_soft_limit(RLIMIT_CPU, static_cast<rlim_t>(std::ceil(cpu_seconds_used() + limits_.cpu_seconds + 1.0)));
    timer.arm(limits_.cpu_seconds);
    std::string result;
    try {
      result = work_(input);
    } catch (const std::bad_alloc&) {
      ::_exit(kExitOutOfMemory);
    }
    timer.arm(0.0);
    if (!send(out, result)) break;
  }
  ::_exit(0);
}

bool ReaderChild::start() {
  int down[2], up[2];
  if (::pipe2(down, O_CLOEXEC) != 0) return false;
  if (::pipe2(up, O_CLOEXEC) != 0) {
    ::close(down[0]);
    ::close(down[1]);
    return false;
  }
  pid_ = ::fork();
  if (pid_ == 0) {
    ::close(down[1]);
    ::close(up[0]);
    child_main(down[0], up[1]);
  }
  ::close(down[0]);
  ::close(up[1]);
  to_child_ = down[1];
  from_child_ = up[0];
  inputs_ = 0;
  if (pid_ < 0) {
    ::close(to_child_);
    ::close(from_child_);
    return false;
  }
  return true;
}

ChildResult ReaderChild::died(bool timed_out) {
  ::close(to_child_);
  ::close(from_child_);
  int status = 0;
  // Past the wall limit, SIGXCPU first: the child prints where it was (child_report.hpp), so a
  // loop on a loaded machine is still told apart; SIGKILL if it is still there after that.
  if (timed_out) ::kill(pid_, SIGXCPU);
  if (!timed_out || !wait_for(pid_, status, limits_.wall_seconds / 2)) {
    if (timed_out) ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
  ChildResult r;
  if (timed_out) {
    r.status = ChildStatus::TimedOut;
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
    r.status = r.signal == SIGXCPU || r.signal == SIGKILL ? ChildStatus::CpuLimit
               : r.signal == SIGABRT                      ? ChildStatus::Aborted
                                                          : ChildStatus::Crashed;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kExitOutOfMemory) {
    r.status = ChildStatus::OutOfMemory;
  } else {
    r.detail = "it exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  return r;
}

ChildResult ReaderChild::run(const std::string& input) {
  if (pid_ > 0 && inputs_ >= kInputsPerChild) {
    ::close(to_child_);  // the child sees end of file and exits
    ::close(from_child_);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  if (pid_ <= 0 && !start()) {
    ChildResult r;
    r.detail = "the reader child could not be started";
    return r;
  }
  ++inputs_;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits_.wall_seconds));
  bool timed_out = false;
  ChildResult r;
  if (!send(to_child_, input) || !receive(from_child_, r.output, &deadline, timed_out)) return died(timed_out);
  r.status = ChildStatus::Done;
  return r;
}

}  // namespace kerf::fuzz
