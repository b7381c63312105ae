// kerf-sim as a child process, for `kerf-run --sim`: started with fork/exec, its
// `serial /dev/pts/N` line read from its standard output, stopped with SIGTERM at the end.
//
// How to use it: SimChild sim(find_sim_executable(), args); sim.device() is the link to
// open; sim.stop() (also done by the destructor) ends it and waits for it.
// It does not choose kerf-sim's arguments beyond what it is given.
#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace kerf::executor {

class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// $KERF_SIM if set, else kerf-sim beside this program (/proc/self/exe). Throws SimError.
std::string find_sim_executable();

class SimChild {
 public:
  // Starts `exe args...` and waits (at most `timeout_wall_s`) for its serial line. Throws
  // SimError if it cannot start or says something else.
  SimChild(const std::string& exe, const std::vector<std::string>& args, double timeout_wall_s);
  ~SimChild();
  SimChild(const SimChild&) = delete;
  SimChild& operator=(const SimChild&) = delete;

  const std::string& device() const { return device_; }
  // SIGTERM, then wait (at most `timeout_wall_s`, then SIGKILL). Returns its exit status, or
  // -1 if it did not exit normally. Idempotent.
  int stop(double timeout_wall_s);

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  int status_ = -1;
  std::string device_;
};

}  // namespace kerf::executor
