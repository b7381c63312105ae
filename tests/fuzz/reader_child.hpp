// A child process that reads fuzz inputs one after another for a fuzz target, so that a
// third-party library's crash, abort or endless loop ends the child, not the fuzzer, as in
// kerf (formats/isolated_call.hpp), without the cost of a new process per input: a fork and
// the copy-on-write faults after it cost ten times what reading a small mesh does.
//
// Use: ReaderChild child(work, limits); child.run(input) sends the input, `work` runs on it in
// the child and its bytes come back. When the child dies on an input, run() returns how
// (ChildResult's status and signal), and the next run() starts a new child. Each input gets
// limits.cpu_seconds of CPU time and limits.wall_seconds (then SIGXCPU, so that the child can
// print where it was, and SIGKILL half that time later); the child gets limits.memory_bytes of
// address space beyond its start, and is replaced after kInputsPerChild inputs so that what
// a library leaks or keeps between inputs stays bounded.
// It does NOT isolate inputs from each other the way kerf's one child per file does: state a
// library keeps between inputs can make a death that the input alone does not cause.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <string>

#include "formats/isolated_call.hpp"

namespace kerf::fuzz {

class ReaderChild {
 public:
  using Work = std::function<std::string(const std::string& input)>;
  // Runs in the child before its first input (the child's own set-up).
  using Prepare = std::function<void()>;

  ReaderChild(Work work, Prepare prepare, const formats::ChildLimits& limits);
  ~ReaderChild();
  ReaderChild(const ReaderChild&) = delete;
  ReaderChild& operator=(const ReaderChild&) = delete;

  formats::ChildResult run(const std::string& input);

 private:
  bool start();
  formats::ChildResult died(bool timed_out);
  [[noreturn]] void child_main(int in, int out) const;

  Work work_;
  Prepare prepare_;
  formats::ChildLimits limits_;
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
  size_t inputs_ = 0;  // read by the current child
};

}  // namespace kerf::fuzz
