// SIGINT and SIGTERM as a readable descriptor (signalfd), so the run loop's poll() sees them
// with no handler and no global flag. Blocks the two signals while it lives.
#pragma once

#include <signal.h>

namespace kerf::sim {

// Usage: SignalWatch w; poll w.fd() with the others; when readable, w.take() says which.
class SignalWatch {
 public:
  SignalWatch();  // throws OutputError
  ~SignalWatch();
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;

  int fd() const { return fd_; }
  int take();  // the signal number read, 0 if none

 private:
  int fd_ = -1;
  sigset_t old_{};
};

}  // namespace kerf::sim
