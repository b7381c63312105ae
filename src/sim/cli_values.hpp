// Command-line values of kerf-sim that need more than a number: the start pose.
// (Fault specs: faults.hpp.) Does NOT touch CLI11; the main program wires these in.
#pragma once

#include <stdexcept>
#include <string>

#include "sim/robot.hpp"

namespace kerf::sim {

class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// "X,Y,THETA": mm, mm, rad, three finite numbers. Throws UsageError.
Pose parse_start(const std::string& text);

}  // namespace kerf::sim
