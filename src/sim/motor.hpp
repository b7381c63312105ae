// One wheel of the simulated Create: from the last Drive Direct command (mm/s) to the speed
// the wheel actually turns at. Pipeline, in order: nothing when the Open Interface is not in
// Safe or Full; dead band; gain and offset; saturation; a pause when the wheel reverses
// (gear backlash: the motor turns, the wheel does not); a first-order lag.
// Does NOT integrate the pose or know about the other wheel (Robot does).
#pragma once

#include "sim/sim_profile.hpp"

namespace kerf::sim {

// Usage: construct with the wheel's MotorProfile, call step(dt, command, enabled, stalled)
// once per simulation step, read speed().
class WheelMotor {
 public:
  explicit WheelMotor(const MotorProfile& profile) : p_(profile) {}

  // The speed (mm/s) the motor drives toward for command c before the pause and the lag:
  // 0 inside the dead band, else gain * c + offset limited to +-saturation.
  double target_for(double command) const;

  // Advances dt seconds and returns the new wheel speed (mm/s). enabled: the Open Interface
  // is in Safe or Full (else the target is 0). stalled: the wheel is held dead (speed 0).
  double step(double dt, double command, bool enabled, bool stalled);

  double speed() const { return speed_; }        // mm/s, signed
  bool pausing() const { return pause_left_ > 0; }
  double pause_left() const { return pause_left_; }  // s of reversal pause still to go

 private:
  double follow(double dt, double target);

  MotorProfile p_;
  double speed_ = 0.0;     // mm/s
  int direction_ = 0;      // sign of the last actual motion; 0 before the wheel first moves
  double pause_left_ = 0;  // s
  int pause_sign_ = 0;     // direction the pause is for
};

}  // namespace kerf::sim
