// Runs a piece of work in a forked child process under CPU-time, memory and wall-clock limits
// and hands back the bytes it produced, so a crash, abort, endless loop or runaway allocation
// inside third-party code (assimp) ends the child, not kerf.
//
// Use:
//   1. Fill ChildLimits (defaults suit a mesh import).
//   2. Call run_isolated(limits, work): `work` runs in the child and returns its result as
//      bytes (serialise whatever you need; exceptions must be caught inside `work`, except
//      std::bad_alloc, which is reported as ChildStatus::OutOfMemory).
//   3. Look at ChildResult::status; only on Done is `output` what `work` returned.
//
// It does NOT sandbox: the child shares the file system and may write files. The child's
// stderr is captured (its last line is ChildResult::diagnostic), its stdout stays the
// parent's. Linux only (fork, setrlimit, memfd).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace kerf::formats {

struct ChildLimits {
  // CPU seconds the child may use (RLIMIT_CPU). 10 s reads a 10^6-triangle STL with room to
  // spare on a slow machine; a truncated PLY that sends assimp into an endless loop must end
  // well before the mutation test's 20 s hang limit (tests/bad/mutate.py, ReadMesh tests).
  double cpu_seconds = 10.0;
  // Wall-clock seconds before the child is killed: covers a child blocked rather than busy
  // (a lock held by another thread at fork time). Twice the CPU limit on a loaded machine.
  double wall_seconds = 30.0;
  // Address space the child may add to the parent's (RLIMIT_AS over the current size);
  // 0 = no limit. 2 GiB holds assimp's scene for tens of millions of triangles.
  size_t memory_bytes = size_t{2} << 30;
};

enum class ChildStatus {
  Done,         // the work returned; output holds its bytes
  Crashed,      // killed by a signal other than the limits' (SIGSEGV, SIGBUS, ...)
  Aborted,      // SIGABRT: an assertion inside the library
  CpuLimit,     // ran past cpu_seconds
  OutOfMemory,  // an allocation failed under memory_bytes
  TimedOut,     // ran past wall_seconds without finishing
  Failed,       // the child could not be started or ended in an unexpected way
};

struct ChildResult {
  ChildStatus status = ChildStatus::Failed;
  std::string output;  // the work's bytes (Done only)
  int signal = 0;      // the signal that ended the child (Crashed, Aborted)
  std::string detail;  // why, for Failed
  std::string diagnostic;  // the last line the child printed on stderr (which is captured)
};

ChildResult run_isolated(const ChildLimits& limits, const std::function<std::string()>& work);

// "segmentation fault (SIGSEGV)", for messages.
std::string describe_signal(int signal);

}  // namespace kerf::formats
