// The watchdog: a thread that sends a zero wheel command when the control loop has not sent
// a fresh one for a while (a solve that hangs, a stalled process), because the Create keeps
// driving on its last command for ever.
//
// How to use it: Watchdog dog(clock, timeout, [&]{ link.send_zero(); }); dog.start();
// dog.kick() after every command the loop sends; fired() tells the loop it fired;
// dog.stop() before the link goes. It does not end the run: the loop does, when it sees
// fired().
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "executor/clock.hpp"

namespace kerf::executor {

class Watchdog {
 public:
  Watchdog(Clock& clock, double timeout, std::function<void()> send_zero);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  void start();
  void kick();
  void stop();
  bool fired() const { return fired_.load(); }

 private:
  void run();
  Clock& clock_;
  double timeout_;
  std::function<void()> send_zero_;
  std::atomic<double> last_kick_{0.0};
  std::atomic<bool> fired_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
  bool running_ = false;  // guarded by mutex_
  std::thread thread_;
};

}  // namespace kerf::executor
