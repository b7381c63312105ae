// Independent tasks run side by side on a few threads: the outputs of one plan (plan.json,
// G-code, each report format, each file written) need only the plan and its trajectory,
// which nothing changes once they are made.
//
// Use:
//   std::vector<std::function<void()>> tasks = {...};  // each writes only its own result
//   run_concurrently(tasks, threads);                   // returns when every task has ended
//
// It does NOT cancel the others when one throws: each task is independent, and each runs to
// its end. Once all have ended, the exception of the task listed first is rethrown, so the
// caller sees the same error however the threads were scheduled. Nor does it keep threads
// between calls: a call starts its own (at most threads - 1 besides the caller's) and joins
// them, which costs tens of microseconds against outputs that take tens of milliseconds.
#pragma once

#include <functional>
#include <span>

namespace kerf::pipeline {

// Runs every task once, on up to `threads` threads counting the caller's (0 or 1: all on the
// caller's thread, in order). Rethrows the exception of the lowest-indexed task that threw.
void run_concurrently(std::span<const std::function<void()>> tasks, unsigned threads);

// One thread per core, as std::thread::hardware_concurrency() counts them (at least 1).
unsigned cores();

}  // namespace kerf::pipeline
