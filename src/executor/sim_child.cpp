#include "executor/sim_child.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

namespace kerf::executor {

namespace {

constexpr const char* kSerialPrefix = "serial ";
// How often stop() looks whether the child has gone.
constexpr auto kReapEvery = std::chrono::milliseconds(10);

using WallClock = std::chrono::steady_clock;

std::string read_line(int fd, double timeout_wall_s) {
  const auto deadline = WallClock::now() + std::chrono::duration_cast<WallClock::duration>(
                                               std::chrono::duration<double>(timeout_wall_s));
  std::string line;
  char c = 0;
  while (line.size() < 4096) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - WallClock::now()).count();
    if (left <= 0) throw SimError("kerf-sim said nothing within " + std::to_string(timeout_wall_s) + " s");
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
    const ssize_t n = ::read(fd, &c, 1);
    if (n == 0) throw SimError("kerf-sim exited before naming its serial link" + (line.empty() ? "" : ": " + line));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw SimError(std::string("reading kerf-sim's output: ") + std::strerror(errno));
    }
    if (c == '\n') return line;
    line.push_back(c);
  }
  throw SimError("kerf-sim's first line is too long");
}

}  // namespace

std::string find_sim_executable() {
  if (const char* env = std::getenv("KERF_SIM"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw SimError("cannot find this program's folder: " + ec.message() + " (set KERF_SIM)");
  const std::filesystem::path beside = self.parent_path() / "kerf-sim";
  if (::access(beside.c_str(), X_OK) != 0)
    throw SimError("no kerf-sim beside " + self.string() + " (set KERF_SIM to its path)");
  return beside.string();
}

SimChild::SimChild(const std::string& exe, const std::vector<std::string>& args, double timeout_wall_s) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw SimError(std::string("pipe: ") + std::strerror(errno));
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw SimError(std::string("fork: ") + std::strerror(errno));
  }
  if (pid_ == 0) {
    // A group of its own: Ctrl-C on the terminal reaches kerf-run only, which stops the
    // robot first and then the simulator.
    ::setpgid(0, 0);
    ::dup2(fds[1], STDOUT_FILENO);
    ::execv(exe.c_str(), argv.data());
    const char msg[] = "kerf-run: cannot start kerf-sim\n";
    [[maybe_unused]] const ssize_t w = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(fds[1]);
  out_fd_ = fds[0];
  try {
    const std::string line = read_line(out_fd_, timeout_wall_s);
    if (line.rfind(kSerialPrefix, 0) != 0) throw SimError("kerf-sim's first line is not 'serial DEVICE': " + line);
    device_ = line.substr(std::strlen(kSerialPrefix));
  } catch (...) {
    stop(timeout_wall_s);
    throw;
  }
}

SimChild::~SimChild() {
  // Far more than kerf-sim needs to close its files; then it is killed.
  constexpr double kStopWait = 5.0;
  stop(kStopWait);
}

int SimChild::stop(double timeout_wall_s) {
  if (pid_ <= 0) return status_;
  ::kill(pid_, SIGTERM);
  const auto deadline = WallClock::now() + std::chrono::duration_cast<WallClock::duration>(
                                               std::chrono::duration<double>(timeout_wall_s));
  int raw = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid_, &raw, WNOHANG);
    if (r == pid_) break;
    if (r < 0 && errno != EINTR) break;
    if (WallClock::now() >= deadline) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &raw, 0);
      break;
    }
    std::this_thread::sleep_for(kReapEvery);
  }
  status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  pid_ = -1;
  if (out_fd_ >= 0) ::close(out_fd_);
  out_fd_ = -1;
  return status_;
}

}  // namespace kerf::executor
