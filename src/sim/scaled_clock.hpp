// The simulator's clock: seconds since construction, running `scale` times faster than the
// wall clock (docs/executor.md, Time). Does NOT sleep.
#pragma once

#include <chrono>

namespace kerf::sim {

class ScaledClock {
 public:
  explicit ScaledClock(double scale) : scale_(scale), start_(std::chrono::steady_clock::now()) {}
  double now() const { return scale_ * wall_since_start(); }           // scaled s
  double wall_since_start() const {                                    // wall s
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double scale() const { return scale_; }

 private:
  double scale_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace kerf::sim
