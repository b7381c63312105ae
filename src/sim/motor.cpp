#include "sim/motor.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::sim {

namespace {

// Below this speed (mm/s) a wheel counts as at rest when its direction is remembered: the
// lag only approaches zero, so a decaying wheel keeps its direction.
constexpr double kMovingSpeed = 1e-3;

int sign(double v) { return (v > 0) - (v < 0); }

}  // namespace

double WheelMotor::target_for(double command) const {
  if (std::abs(command) < p_.dead_band || command == 0) return 0.0;
  return std::clamp(p_.gain * command + p_.offset, -p_.saturation, p_.saturation);
}

double WheelMotor::follow(double dt, double target) {
  const double blend = p_.tau > 0 ? 1.0 - std::exp(-dt / p_.tau) : 1.0;
  speed_ += (target - speed_) * blend;
  return speed_;
}

double WheelMotor::step(double dt, double command, bool enabled, bool stalled) {
  if (stalled) {
    speed_ = 0.0;
    pause_left_ = 0.0;
    return speed_;
  }
  const double target = enabled ? target_for(command) : 0.0;
  const int want = sign(target);
  if (pause_left_ > 0 && want == -pause_sign_) pause_left_ = 0.0;  // no longer a reversal
  if (pause_left_ <= 0 && want != 0 && direction_ != 0 && want != direction_) {
    pause_left_ = p_.reversal_dwell.at(std::abs(target));
    pause_sign_ = want;
  }
  if (pause_left_ > 0) {
    // A zero target stops the pause's clock without undoing it (the backlash taken up stays).
    if (want != 0) pause_left_ -= dt;
    if (pause_left_ <= 0) direction_ = pause_sign_;
    return follow(dt, 0.0);
  }
  follow(dt, target);
  if (std::abs(speed_) > kMovingSpeed) direction_ = sign(speed_);
  return speed_;
}

}  // namespace kerf::sim
