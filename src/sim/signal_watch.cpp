#include "sim/signal_watch.hpp"

#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "sim/output_file.hpp"

namespace kerf::sim {

SignalWatch::SignalWatch() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  if (::sigprocmask(SIG_BLOCK, &set, &old_) != 0)
    throw OutputError(std::string("sigprocmask: ") + std::strerror(errno));
  fd_ = ::signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd_ < 0) {
    // The destructor does not run for a constructor that throws: restore the mask here, or
    // SIGINT and SIGTERM would stay blocked and the process could not be stopped by them.
    const int error = errno;
    ::sigprocmask(SIG_SETMASK, &old_, nullptr);
    throw OutputError(std::string("signalfd: ") + std::strerror(error));
  }
}

SignalWatch::~SignalWatch() {
  if (fd_ >= 0) ::close(fd_);
  ::sigprocmask(SIG_SETMASK, &old_, nullptr);
}

int SignalWatch::take() {
  signalfd_siginfo info{};
  const ssize_t n = ::read(fd_, &info, sizeof info);
  return n == static_cast<ssize_t>(sizeof info) ? static_cast<int>(info.ssi_signo) : 0;
}

}  // namespace kerf::sim
