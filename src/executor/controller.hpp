// What the loop asks of a controller: wheel speeds for a horizon of reference steps. The
// MPC (kerf_mpc) is the one kerf-run uses; the interface lets the loop be exercised with a
// plain feed-forward controller where an optimiser is beside the point.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "executor/mpc/mpc.hpp"

namespace kerf::executor {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual MpcResult solve(const Pose2& now, std::span<const ReferenceStep> reference) = 0;
  virtual void reset() = 0;
};

// The Ipopt MPC.
std::unique_ptr<Controller> make_mpc_controller(const MpcConfig& config);

// Runs another controller's solves on a thread of its own and waits for each at most a
// budget of wall time: a solve that takes longer (the optimiser stuck, the computer busy)
// is reported Failed, so the loop sends the feed-forward and keeps its period instead of
// going silent. The late solve finishes in the background and its answer is dropped; while
// it runs, further solves are Failed at once.
// How to use it: wrap the MPC, DeadlineController c(make_mpc_controller(cfg), budget).
class DeadlineController final : public Controller {
 public:
  DeadlineController(std::unique_ptr<Controller> inner, double budget_wall_s);
  ~DeadlineController() override;
  MpcResult solve(const Pose2& now, std::span<const ReferenceStep> reference) override;
  void reset() override;  // applied before the next solve
  int late() const { return late_; }  // solves that missed the budget or found it busy

 private:
  void work();
  std::unique_ptr<Controller> inner_;
  double budget_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool quit_ = false, busy_ = false, has_request_ = false, reset_ = false, done_ = false;
  Pose2 pose_;
  std::vector<ReferenceStep> reference_;
  MpcResult result_;
  int late_ = 0;
  std::thread thread_;
};

// Sends the feed-forward of each step, unchanged (no feedback at all).
class FeedForwardController final : public Controller {
 public:
  MpcResult solve(const Pose2& now, std::span<const ReferenceStep> reference) override;
  void reset() override {}
};

}  // namespace kerf::executor
