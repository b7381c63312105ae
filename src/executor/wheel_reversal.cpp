#include "executor/wheel_reversal.hpp"

#include <cmath>

namespace kerf::executor {

void WheelReversal::sent(double speed, double step) {
  const int s = (speed > 0) - (speed < 0);
  if (s == 0) return;  // no motion asked: the pause's clock stops
  if (committed_ == 0 || s == committed_) {
    committed_ = s;  // a first motion takes no pause; the old direction drops one
    pending_ = 0;
    pause_left_ = 0.0;
    return;
  }
  if (pending_ != s) {
    pending_ = s;
    pause_left_ = dwell_.at(std::abs(speed));
  }
  pause_left_ -= step;
  if (pause_left_ <= 0.0) {
    committed_ = s;
    pending_ = 0;
    pause_left_ = 0.0;
  }
}

}  // namespace kerf::executor
