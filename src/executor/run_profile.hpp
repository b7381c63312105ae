// Reads the executor's tables of a robot profile: [link], [pose], [control] and
// [control.calibration] (docs/profiles.md), next to the [robot] table the planner reads.
// Strict: an unknown key or table, a value of the wrong type or out of range is an
// InputError naming the file, the line and the key. It does not check that the values suit
// a particular robot (that a baud rate is one the robot speaks, say).
#pragma once

#include <string>
#include <vector>

#include "executor/run_options.hpp"

namespace kerf::executor {

// The paper's robot: formats::default_robot_profile() with the executor defaults.
RunProfile default_run_profile();

// Throws formats::InputError(path, "line N (key)", reason).
RunProfile read_run_profile(const std::string& path);

// Every setting as a `table.key value` line, for the run log's header.
std::vector<std::string> describe(const RunProfile& p);

}  // namespace kerf::executor
