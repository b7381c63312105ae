// What the loop asks of a controller: wheel speeds for a horizon of reference steps. The
// MPC (kerf_mpc) is the one kerf-run uses; the interface lets the loop be exercised with a
// plain feed-forward controller where an optimiser is beside the point.
#pragma once

#include <memory>
#include <span>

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

// Sends the feed-forward of each step, unchanged (no feedback at all).
class FeedForwardController final : public Controller {
 public:
  MpcResult solve(const Pose2& now, std::span<const ReferenceStep> reference) override;
  void reset() override {}
};

}  // namespace kerf::executor
