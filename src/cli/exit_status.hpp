// The exit statuses of kerf, kerf-sim and kerf-run, named once (README, Commands; docs/design.md,
// Contracts). A command's callback sets one; main() returns code(status).
// Only the names and their order of severity: no printing, no exit().
#pragma once

namespace kerf::cli {

enum class ExitStatus : int {
  Ok = 0,          // done: every check holds, the plan is complete
  Failed = 1,      // bad input, a failed check, a file that cannot be written
  Usage = 2,       // bad usage: an unknown option, a bad value, conflicting arguments
  Incomplete = 3,  // planned, but some of the curve is unreachable (kerf plan)
};

constexpr int code(ExitStatus s) { return static_cast<int>(s); }

// The status of a run over several inputs: any failure wins, then an incomplete plan.
constexpr ExitStatus worse(ExitStatus a, ExitStatus b) {
  auto rank = [](ExitStatus s) {
    switch (s) {
      case ExitStatus::Ok: return 0;
      case ExitStatus::Incomplete: return 1;
      case ExitStatus::Usage: return 2;
      case ExitStatus::Failed: return 3;
    }
    return 3;
  };
  return rank(a) >= rank(b) ? a : b;
}

}  // namespace kerf::cli
