#include "sim/robot.hpp"

#include <cmath>

namespace kerf::sim {

namespace {

// Below this turn per step (rad) sin(x)/x is taken from its series: no 0/0, same digits.
constexpr double kSmallTurn = 1e-4;

double sinc(double x) { return std::abs(x) < kSmallTurn ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

}  // namespace

const char* mode_name(OiMode m) {
  switch (m) {
    case OiMode::Off: return "off";
    case OiMode::Passive: return "passive";
    case OiMode::Safe: return "safe";
    case OiMode::Full: return "full";
  }
  return "off";
}

Pose advance_pose(const Pose& p, double ul, double ur, double wheel_base, double dt) {
  const double v = 0.5 * (ul + ur);
  const double turn = (ur - ul) / wheel_base * dt;
  // The chord of the arc: length v dt sinc(turn / 2), along the heading at mid-step.
  const double chord = v * dt * sinc(0.5 * turn);
  const double mid = p.theta + 0.5 * turn;
  return Pose{p.x + chord * std::cos(mid), p.y + chord * std::sin(mid), p.theta + turn};
}

Robot::Robot(const SimProfile& profile, const Pose& start)
    : profile_(profile), pose_(start), left_(profile.left), right_(profile.right) {}

void Robot::to_passive() {
  mode_ = OiMode::Passive;
  left_cmd_ = right_cmd_ = 0;
}

void Robot::start() { to_passive(); }

void Robot::safe() {
  if (mode_ != OiMode::Off) mode_ = OiMode::Safe;
}

void Robot::full() {
  if (mode_ != OiMode::Off) mode_ = OiMode::Full;
}

bool Robot::drive_direct(int right, int left) {
  if (mode_ != OiMode::Safe && mode_ != OiMode::Full) return false;
  right_cmd_ = right;
  left_cmd_ = left;
  return true;
}

void Robot::step(double dt, const Hazards& h) {
  hazards_ = h;
  if (mode_ == OiMode::Safe && h.drops != 0) to_passive();
  const bool enabled = mode_ == OiMode::Safe || mode_ == OiMode::Full;
  const double ul = left_.step(dt, left_cmd_, enabled, h.stall_left);
  const double ur = right_.step(dt, right_cmd_, enabled, h.stall_right);
  pose_ = advance_pose(pose_, ul, ur, profile_.wheel_base, dt);
}

SensorState Robot::sensors() const {
  SensorState s;
  s.bumps_drops = static_cast<std::uint8_t>(hazards_.bumps | hazards_.drops);
  // A held wheel draws the stall current only while its motor is driven against it.
  const bool enabled = mode_ == OiMode::Safe || mode_ == OiMode::Full;
  if (hazards_.stall_left && enabled && left_.target_for(left_cmd_) != 0.0) s.overcurrents |= packet::kOvercurrentLeft;
  if (hazards_.stall_right && enabled && right_.target_for(right_cmd_) != 0.0) s.overcurrents |= packet::kOvercurrentRight;
  return s;
}

}  // namespace kerf::sim
