// The executor's clock: scaled seconds since it started. Every period, timeout and threshold
// of kerf-run is in these seconds, so `--time-scale K` runs the same run K times sooner.
//
// How to use it: make one ScaledClock per run and hand `Clock&` to the parts that need time;
// tests of the parts that only read time (the pose feed, the reference clock) drive a
// ManualClock instead. Parts that wait on the wall (serial timeouts, the watchdog's looks)
// need a ScaledClock: a ManualClock has no wall time (wall_per_second() is 0).
#pragma once

#include <atomic>
#include <chrono>

namespace kerf::executor {

class Clock {
 public:
  virtual ~Clock() = default;
  // Seconds (scaled) since the clock started. Safe to call from any thread.
  virtual double now() const = 0;
  // Blocks until now() >= t (returns at once if it already is).
  virtual void sleep_until(double t) = 0;
  // Wall seconds per clock second: 1 / K.
  virtual double wall_per_second() const = 0;
};

// The wall clock (steady), running K times faster.
class ScaledClock final : public Clock {
 public:
  explicit ScaledClock(double time_scale = 1.0);
  double now() const override;
  void sleep_until(double t) override;
  double wall_per_second() const override { return 1.0 / scale_; }

 private:
  std::chrono::steady_clock::time_point start_;
  double scale_;
};

// A clock that moves only when told to: sleep_until jumps to t.
class ManualClock final : public Clock {
 public:
  double now() const override { return t_.load(); }
  void sleep_until(double t) override {
    if (t > t_.load()) t_.store(t);
  }
  void advance(double dt) { t_.store(t_.load() + dt); }
  double wall_per_second() const override { return 0.0; }

 private:
  std::atomic<double> t_{0.0};
};

}  // namespace kerf::executor
