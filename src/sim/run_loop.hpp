// kerf-sim's real-time loop: a pseudo-terminal for the serial link, UDP for the pose feed,
// the truth log and the serial capture, all driven by one scaled clock in one thread
// (poll() on the link and the signals, with a deadline for the next output).
// Does NOT parse the command line (src/cli/kerf_sim_main.cpp does).
#pragma once

#include <ostream>
#include <string>

#include "sim/simulator.hpp"

namespace kerf::sim {

struct RunOptions {
  SimSetup setup;
  std::string profile_path;    // for the truth log's header; empty: built-in defaults
  std::string link;            // --link: a symlink to the pty; empty: none
  std::string truth_path;      // --truth; empty: none
  std::string capture_path;    // --serial-capture; empty: none
  int pose_port = 5600;
  double time_scale = 1.0;
};

// Why the loop ended.
enum class RunEnd { PeerClosed, Signal };

// Runs until SIGINT/SIGTERM or until the peer closes the link after a Start. `out` gets the
// one `serial /dev/pts/N` line; `err` every message. Throws OutputError when a file, the pty
// or the socket cannot be made or written; the files written so far are closed whole.
RunEnd run_simulator(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace kerf::sim
