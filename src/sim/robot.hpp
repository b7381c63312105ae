// The simulated Create's body: Open Interface mode, two wheels, and the pose of the blade
// point (midway between the wheels) integrated from the wheels' actual speeds.
// Does NOT parse bytes, keep time or publish anything (Simulator does).
#pragma once

#include <cstdint>

#include "sim/motor.hpp"
#include "sim/sensor_packets.hpp"
#include "sim/sim_profile.hpp"

namespace kerf::sim {

enum class OiMode { Off, Passive, Safe, Full };
const char* mode_name(OiMode m);  // "off", "passive", "safe", "full"

struct Pose {
  double x = 0, y = 0;  // mm
  double theta = 0;     // rad, not wrapped
};

// The pose after dt seconds at constant wheel speeds ul, ur (mm/s) on wheel_base (mm): the
// exact arc (x' = v cos th, y' = v sin th, th' = (ur - ul) / wheel_base, v = (ul + ur) / 2).
Pose advance_pose(const Pose& p, double ul, double ur, double wheel_base, double dt);

// What the world does to the robot at one instant (from the fault schedule).
struct Hazards {
  bool stall_left = false, stall_right = false;  // the wheel is held dead
  std::uint8_t bumps = 0;  // packet 7 bump bits
  std::uint8_t drops = 0;  // packet 7 wheel-drop bits
};

// Usage: construct with the profile and the start pose; apply Open Interface commands as they
// arrive (start, safe, full, drive_direct); call step(dt, hazards) at the simulation rate;
// read pose(), the wheel speeds and sensors().
class Robot {
 public:
  Robot(const SimProfile& profile, const Pose& start);

  void start();  // -> Passive from any mode; the wheels' commands are cleared
  void safe();   // ignored before a Start
  void full();   // ignored before a Start
  // Sets the wheel commands (mm/s); returns false (and ignores them) unless in Safe or Full.
  bool drive_direct(int right, int left);

  // Advances dt seconds. In Safe mode a wheel drop sends the robot to Passive and clears
  // its commands, as a real Create does; in Full mode it only shows in packet 7.
  void step(double dt, const Hazards& h);

  OiMode mode() const { return mode_; }
  const Pose& pose() const { return pose_; }
  double ul() const { return left_.speed(); }   // actual wheel speeds, mm/s
  double ur() const { return right_.speed(); }
  int ul_cmd() const { return left_cmd_; }      // the commands the wheels follow, mm/s
  int ur_cmd() const { return right_cmd_; }
  SensorState sensors() const;                  // as of the last step
  const WheelMotor& left() const { return left_; }
  const WheelMotor& right() const { return right_; }

 private:
  void to_passive();

  SimProfile profile_;
  Pose pose_;
  OiMode mode_ = OiMode::Off;
  WheelMotor left_, right_;
  int left_cmd_ = 0, right_cmd_ = 0;
  Hazards hazards_;
};

}  // namespace kerf::sim
