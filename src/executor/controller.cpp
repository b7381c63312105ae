#include "executor/controller.hpp"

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

MpcResult FeedForwardController::solve(const Pose2&, std::span<const ReferenceStep> reference) {
  MpcResult r;
  r.status = MpcStatus::Solved;
  for (const ReferenceStep& s : reference) r.u.push_back(s.ff);
  return r;
}

}  // namespace kerf::executor
