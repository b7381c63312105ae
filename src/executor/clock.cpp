#include "executor/clock.hpp"

#include <stdexcept>
#include <thread>

namespace kerf::executor {

ScaledClock::ScaledClock(double time_scale) : start_(std::chrono::steady_clock::now()), scale_(time_scale) {
  if (!(time_scale > 0)) throw std::invalid_argument("time scale must be positive");
}

double ScaledClock::now() const {
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start_;
  return wall.count() * scale_;
}

void ScaledClock::sleep_until(double t) {
  const auto wall = std::chrono::duration<double>(t / scale_);
  std::this_thread::sleep_until(start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(wall));
}

}  // namespace kerf::executor
