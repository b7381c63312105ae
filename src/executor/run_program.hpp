// kerf-run as a whole, minus argument parsing and signal handlers (kerf_run_main.cpp):
// reads the plan and the profile, starts kerf-sim if asked, opens the link, the pose feed
// and the log, runs the loop, prints the outcome, and stops kerf-sim.
#pragma once

#include <atomic>
#include <string>

#include "executor/run_options.hpp"

namespace kerf::executor {

// The exit status: 0 the whole program was run, 1 stopped or could not start (the reason
// is printed on stderr). `signal` becomes non-zero when SIGINT or SIGTERM arrives.
int run_program(const RunOptions& options, const std::atomic<int>& signal);

// RUN.log.csv -> RUN.truth.csv (RUN.csv -> RUN.truth.csv, RUN -> RUN.truth.csv).
std::string truth_path_for(const std::string& log_path);

}  // namespace kerf::executor
