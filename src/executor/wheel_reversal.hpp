// What kerf-run believes each wheel's motor is doing about its direction, from the commands
// it has sent. The robot profile's reversal pause ([robot.reversal_dwell]) is gear backlash:
// when a wheel is commanded the other way, the motor turns through the backlash first and the
// wheel does not move. So the pause
//   - starts with the first command in the new direction, its length set by the speed that
//     command asks for (DwellLaw::at);
//   - is served only while the wheel is commanded in the new direction: a zero command stops
//     its clock without undoing it;
//   - is dropped by a command in the old direction: the wheel then turns at once, because it
//     never reversed.
// A wheel that has not moved yet has no direction and no pause to take.
//
// Why the layer needs this: believing a reversal done when its pause was cut short (a slow
// inner wheel rounded to zero) made a later "early" command in the old direction turn the
// wheel at once during a planned stop: the robot turned on the spot at the cardioid's cusp.
//
// How to use it: WheelReversal r; call r.sent(actual_speed, step) once per control period
// with the speed the calibration predicts for the command just sent (0 inside the dead
// band); read committed(), pending() and pause_left(). It does not know the latency: it
// counts the pause when a command is sent, the robot a latency later, and both count the
// same commands.
#pragma once

#include "formats/profile.hpp"

namespace kerf::executor {

class WheelReversal {
 public:
  explicit WheelReversal(const formats::DwellLaw& dwell) : dwell_(dwell) {}

  // One control period of `step` s with a command whose predicted speed is `speed` mm/s.
  void sent(double speed, double step);

  int committed() const { return committed_; }  // the way the wheel turns now: +1, -1, 0 unknown
  int pending() const { return pending_; }      // a reversal toward this sign is being served
  double pause_left() const { return pause_left_; }  // s of it still to serve

 private:
  formats::DwellLaw dwell_;
  int committed_ = 0;
  int pending_ = 0;
  double pause_left_ = 0.0;
};

}  // namespace kerf::executor
