// Coverage from a fuzz target's child process (reader_child.hpp) for the parent's
// libFuzzer. A child counts the code it runs in its own copy of the inline 8-bit coverage
// counters, which dies with it; the child sends its copy back with its result, and the parent
// takes each counter's larger value, so libFuzzer learns from code that ran in the child as
// if it had run in-process.
//
// Use: in the child, reset_counters() before an input and prepend counters_snapshot() to the
// result bytes; in the parent, take_counters(bytes) merges them and returns the rest. A child
// that dies sends nothing.
// It does NOT carry libFuzzer's comparison traces (its table of compared bytes): those of
// the child are lost. child_coverage.cpp is compiled without coverage instrumentation
// (tests/fuzz/CMakeLists.txt): an instrumented file that names the counters' section bounds
// itself keeps the compiler from registering the counters with libFuzzer at all.
#pragma once

#include <string>

namespace kerf::fuzz {

std::string counters_snapshot();
// In a child that reads many inputs: zero before each, so its snapshot is that input's.
void reset_counters();

// Merges the counters at the front of `bytes` into this process's and returns the rest;
// `bytes` shorter than the counters (a child cut off while writing) merges nothing.
std::string take_counters(const std::string& bytes);

}  // namespace kerf::fuzz
