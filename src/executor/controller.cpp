#include "executor/controller.hpp"

#include <chrono>

namespace kerf::executor {

namespace {

class MpcAdapter final : public Controller {
 public:
  explicit MpcAdapter(const MpcConfig& config) : mpc_(config) {}
  MpcResult solve(const Pose2& now, std::span<const ReferenceStep> reference) override {
    return mpc_.solve(now, reference);
  }
  void reset() override { mpc_.reset(); }

 private:
  MpcController mpc_;
};

}  // namespace

std::unique_ptr<Controller> make_mpc_controller(const MpcConfig& config) {
  return std::make_unique<MpcAdapter>(config);
}

DeadlineController::DeadlineController(std::unique_ptr<Controller> inner, double budget_wall_s)
    : inner_(std::move(inner)), budget_(budget_wall_s), thread_([this] { work(); }) {}

DeadlineController::~DeadlineController() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void DeadlineController::reset() {
  std::lock_guard lock(mutex_);
  reset_ = true;
}

MpcResult DeadlineController::solve(const Pose2& now, std::span<const ReferenceStep> reference) {
  std::unique_lock lock(mutex_);
  MpcResult failed;
  failed.status = MpcStatus::Failed;
  failed.solve_ms = budget_ * 1000.0;
  if (busy_) {  // the last one is still running
    ++late_;
    return failed;
  }
  pose_ = now;
  reference_.assign(reference.begin(), reference.end());
  has_request_ = true;
  busy_ = true;
  done_ = false;
  cv_.notify_all();
  if (!cv_.wait_for(lock, std::chrono::duration<double>(budget_), [this] { return done_; })) {
    ++late_;
    return failed;
  }
  return result_;
}

void DeadlineController::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return quit_ || has_request_; });
    if (quit_) return;
    has_request_ = false;
    if (reset_) inner_->reset();
    reset_ = false;
    const Pose2 pose = pose_;
    const std::vector<ReferenceStep> reference = reference_;
    lock.unlock();
    MpcResult r = inner_->solve(pose, reference);
    lock.lock();
    result_ = std::move(r);
    busy_ = false;
    done_ = true;
    cv_.notify_all();
  }
}

MpcResult FeedForwardController::solve(const Pose2&, std::span<const ReferenceStep> reference) {
  MpcResult r;
  r.status = MpcStatus::Solved;
  for (const ReferenceStep& s : reference) r.u.push_back(s.ff);
  return r;
}

}  // namespace kerf::executor
