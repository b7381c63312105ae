// Whose code a fuzz target's child process (reader_child.hpp) died in: assimp's or
// kerf's. The child's sanitizer reports and stacks go to files in a folder of the parent's;
// the parent reads them after a death and names the owner by the same rule as
// scripts/fuzz's owner() (docs/fuzzing.md, "Whose finding it is"): the first frame that is
// code decides, in libassimp assimp's, with a source file in formats/, src/ or exporters/ of
// this repository kerf's; the sanitizers', libFuzzer's, the C and C++ runtimes' and this
// harness's own frames (tests/fuzz/) are passed over.
//
// Use: one ChildReports per process; share_symbolizer() before the first child;
// prepare_child() first thing in the child; after the child ended other than normally,
// resync_symbolizer(), then take(), in the parent.
// It does NOT see a child killed by SIGKILL (the wall-clock limit): no stack, Owner::Unknown.
#pragma once

#include <sys/types.h>

#include <string>

namespace kerf::fuzz {

enum class Owner { Unknown, Assimp, Kerf };

struct ChildReport {
  Owner owner = Owner::Unknown;
  std::string text;  // every report the child left, for the log
  // Stopped by a signal while waiting on one of the sanitizer runtime's own locks (its stack
  // depot's, its allocator's): a lock no code of the child's one thread holds, so whatever
  // frames lie beneath, the child was stuck, not running them.
  bool in_runtime_lock = false;
};

class ChildReports {
 public:
  ChildReports();   // makes the folder (under $TMPDIR)
  ~ChildReports();  // removes it
  ChildReports(const ChildReports&) = delete;
  ChildReports& operator=(const ChildReports&) = delete;

  // In the child: reports into the folder; libFuzzer's crash handling off (it would save the
  // input as the parent's crash and print its own lines); SIGABRT, SIGXCPU, SIGILL, SIGFPE and
  // SIGTRAP print the stack, then end the child as they would have.
  void prepare_child() const;

  // In the parent: reads and removes the reports the last child left.
  ChildReport take() const;

  // In the parent, before the first child: starts the sanitizers' llvm-symbolizer here, so
  // that every child forked later prints its stack through that one process instead of
  // starting its own (a fresh one per dying child took a third of fuzz_mesh's time). The
  // children use it one at a time, as the parent waits for each.
  void share_symbolizer();
  // In the parent, after a child died: a child that died while it talked to the shared
  // symbolizer (killed at the wall limit, or crashed inside its own stack printing) may have
  // left half a question or answer there, and every later answer would belong to the
  // question before it. The parent asks where one of its own functions is; when the answer
  // does not name it, or the symbolizer is gone, it ends the symbolizer and stops sharing:
  // each child from then on starts its own (slower, never wrong).
  void resync_symbolizer();
  bool sharing_symbolizer() const { return sharing_; }

 private:
  std::string dir_;
  bool sharing_ = false;
  pid_t symbolizer_ = -1;  // the shared one's process
};

}  // namespace kerf::fuzz
