// The simulated robot's parameters (docs/sim.md): the paper's iRobot Create carrying a jigsaw,
// with the flaws its authors measured or named. Read from the [sim] table of a TOML file
// (samples/create-sim.toml); every key is optional and keeps its default.
// Does NOT read the planner's [robot] table: the simulator is the robot, not a plan of it.
#pragma once

#include <string>

#include "formats/profile.hpp"

namespace kerf::sim {

// Every default, named once; docs/sim.md gives the source of each.
namespace defaults {
inline constexpr double kWheelBase = 258.0;   // mm: the first iRobot Create
// actual = gain * command + offset, the paper authors' fit of their robot's wheels.
inline constexpr double kGainLeft = 0.855;
inline constexpr double kGainRight = 0.7337;
inline constexpr double kOffsetLeft = -1.889;  // mm/s
inline constexpr double kOffsetRight = -0.611; // mm/s
// mm/s: our estimate; the paper calls the dead band significant without a figure.
inline constexpr double kDeadBand = 5.0;
// mm/s: our estimate for the loaded robot (batteries and saw); far above cutting speeds.
inline constexpr double kSaturation = 300.0;
// s: our choice; a wheel at 25 mm/s falls below 1 mm/s 0.16 s after a zero command.
inline constexpr double kTau = 0.05;
// s: our estimate of an XBee serial hop for a few bytes.
inline constexpr double kLinkLatency = 0.01;
// s: our estimate of motion-capture processing and delivery.
inline constexpr double kPoseLatency = 0.02;
inline constexpr double kPoseSigmaXy = 1.0;       // mm: the paper's Vicon accuracy
// rad: markers ~280 mm apart, each 1 mm off, give a heading error near sqrt(2) / 280.
inline constexpr double kPoseSigmaTheta = 0.005;
inline constexpr double kPoseRate = 100.0;        // Hz: a common motion-capture output rate
}  // namespace defaults

// One wheel's speed pipeline: command (mm/s) -> dead band -> gain and offset -> saturation
// -> reversal pause -> first-order lag.
struct MotorProfile {
  double gain = 1.0;                           // actual / commanded
  double offset = 0.0;                         // mm/s added after the gain
  double dead_band = defaults::kDeadBand;      // mm/s: |c| below this gives no motion
  double saturation = defaults::kSaturation;   // mm/s: largest |target|
  double tau = defaults::kTau;                 // s: first-order lag toward the target
  formats::DwellLaw reversal_dwell;            // pause when the wheel's direction reverses
};

// A wheel with its own gain and offset and the shared defaults for the rest.
inline MotorProfile wheel_with(double gain, double offset) {
  MotorProfile m;
  m.gain = gain;
  m.offset = offset;
  return m;
}

struct SimProfile {
  std::string name = "create-sim";
  double wheel_base = defaults::kWheelBase;  // mm between the wheels; the blade is midway
  MotorProfile left = wheel_with(defaults::kGainLeft, defaults::kOffsetLeft);
  MotorProfile right = wheel_with(defaults::kGainRight, defaults::kOffsetRight);
  double link_latency = defaults::kLinkLatency;  // s from a byte's arrival to its effect
  double pose_latency = defaults::kPoseLatency;  // s: pose published at t is the truth at t - it
  double pose_sigma_xy = defaults::kPoseSigmaXy;        // mm, Gaussian, on x and on y
  double pose_sigma_theta = defaults::kPoseSigmaTheta;  // rad, Gaussian
  double pose_rate = defaults::kPoseRate;               // Hz
};

// Reads the [sim] table and its sub-tables [sim.motor] (both wheels), [sim.left] and
// [sim.right] (gain, offset), [sim.reversal_dwell] and [sim.pose]. Unknown keys, non-numbers
// and out-of-range values throw formats::InputError(path, "line N (key)", reason).
SimProfile read_sim_profile(const std::string& path);

// The profile as `key value` lines, one per parameter, for the truth log's header.
std::string describe(const SimProfile& p);

}  // namespace kerf::sim
