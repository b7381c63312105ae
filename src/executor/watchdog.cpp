#include "executor/watchdog.hpp"

#include <chrono>

namespace kerf::executor {

namespace {
// How often the watchdog looks, as a fraction of its timeout: it fires at most a tenth late.
constexpr double kLookFraction = 0.1;
}  // namespace

Watchdog::Watchdog(Clock& clock, double timeout, std::function<void()> send_zero)
    : clock_(clock), timeout_(timeout), send_zero_(std::move(send_zero)) {}

Watchdog::~Watchdog() { stop(); }

void Watchdog::start() {
  last_kick_ = clock_.now();
  std::lock_guard lock(mutex_);
  running_ = true;
  thread_ = std::thread([this] { run(); });
}

void Watchdog::kick() { last_kick_ = clock_.now(); }

void Watchdog::stop() {
  {
    std::lock_guard lock(mutex_);
    running_ = false;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Watchdog::run() {
  const auto look = std::chrono::duration<double>(timeout_ * kLookFraction * clock_.wall_per_second());
  std::unique_lock lock(mutex_);
  while (running_) {
    cv_.wait_for(lock, look);
    if (!running_) break;
    // Once fired it sends zero again every timeout while the loop stays silent.
    if (clock_.now() - last_kick_.load() > timeout_) {
      fired_ = true;
      send_zero_();
      last_kick_ = clock_.now();  // again after another timeout, not on every look
    }
  }
}

}  // namespace kerf::executor
