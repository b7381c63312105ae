// Faults on demand (docs/executor.md, kerf-sim): parsing `--fault` specs strictly and
// answering, for any time of the simulator's clock, which are in effect.
// Does NOT act on them (Simulator and the run loop do).
#pragma once

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/robot.hpp"

namespace kerf::sim {

enum class FaultKind { PoseStop, PoseJump, WheelStall, SerialFreeze, Bump, WheelDrop };
enum class Side { Left, Right, Both };

struct Fault {
  FaultKind kind = FaultKind::PoseStop;
  double at = 0;           // s of the simulator's clock
  double jump_mm = 50.0;   // PoseJump: shift of published x, mm
  Side side = Side::Left;  // WheelStall (left|right), Bump and WheelDrop (default both)
  double duration = std::numeric_limits<double>::infinity();  // SerialFreeze, s
  std::string spec;        // as given
};

// A malformed spec; what() says which and why, for a usage error.
class FaultSpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// kind@T[:ARG] with kind one of pose-stop, pose-jump[:MM], wheel-stall[:left|right],
// serial-freeze[:S], bump[:left|right|both], wheel-drop[:left|right|both]; T >= 0 s.
// Throws FaultSpecError.
Fault parse_fault(const std::string& spec);

// Usage: build from the parsed faults, then ask at any time t (s).
class FaultSchedule {
 public:
  FaultSchedule() = default;
  explicit FaultSchedule(std::vector<Fault> faults) : faults_(std::move(faults)) {}

  bool pose_stopped(double t) const;
  double pose_shift_x(double t) const;  // mm added to published x (the jumps in effect)
  bool serial_frozen(double t) const;
  double serial_thaw(double t) const;   // when a freeze in effect at t ends (inf: never)
  Hazards hazards(double t) const;      // stalls, bumps, wheel drops in effect at t
  const std::vector<Fault>& faults() const { return faults_; }

 private:
  std::vector<Fault> faults_;
};

}  // namespace kerf::sim
