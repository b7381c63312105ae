// The MPC's objective in condensed (single-shooting) form: a function of the 2N wheel speeds
// alone, the states being the RK4 rollout from the start pose. Value, gradient and the exact
// Hessian (including the second derivatives of the rollout), evaluated by hand.
//
// Cost, for k = 1..N with e_k the predicted pose after step k minus reference step k-1:
//   along_k^2 * w_along + cross_k^2 * w_cross + dtheta_k^2 * w_heading
//   + w_input * |u_{k-1} - feed-forward_{k-1}|^2,
// where along and cross are the position error rotated into the reference heading.
//
// How to use it: construct with the horizon and model, set_problem() once per solve, then
// call value(), gradient(), hessian() at any u (u = l0, r0, l1, r1, ... in mm/s). The rollout
// and its Jacobian are cached for the last u, so the three calls at one u cost one rollout.
// It does NOT know the constraints (they are linear; see MpcTnlp) nor Ipopt.
#pragma once

#include <Eigen/Dense>

#include <span>
#include <vector>

#include "executor/mpc/diff_drive_rk4.hpp"
#include "executor/mpc/mpc.hpp"

namespace kerf::executor::mpc_detail {

class CondensedCost {
 public:
  CondensedCost(int horizon, double step_s, double wheel_base_mm, const MpcWeights& weights);

  // `start` is the pose at the start of step 0; `reference` has `horizon` steps.
  void set_problem(const StateXyt& start, std::span<const ReferenceStep> reference);

  int variables() const { return 2 * horizon_; }
  // Entries of the Hessian's lower triangle, row by row: (0,0), (1,0), (1,1), (2,0), ...
  int hessian_entries() const { return variables() * (variables() + 1) / 2; }
  void hessian_structure(int* rows, int* cols) const;

  double value(const double* u);
  void gradient(const double* u, double* grad);
  // obj_factor times the Hessian, in hessian_structure()'s order.
  void hessian(const double* u, double obj_factor, double* values);

  // The predicted states after steps 1..N for inputs u.
  std::vector<StateXyt> rollout(const double* u);

 private:
  void evaluate(const double* u);
  void rollout_and_residuals();
  void residual_jacobian();
  void rollout_hessian();

  int horizon_;
  double h_;
  double d_;
  MpcWeights weights_;
  StateXyt start_;
  std::vector<ReferenceStep> ref_;

  // Cache for the last u.
  bool cached_ = false;
  Eigen::VectorXd u_;            // 2N wheel speeds
  Eigen::VectorXd v_, w_;        // N forward and turn speeds
  std::vector<StateXyt> state_;  // N + 1 states, state_[0] = start
  std::vector<Rk4Terms> terms_;  // N steps
  Eigen::VectorXd residual_;     // 3N: sqrt(weight) * (along, cross, heading) per step
  Eigen::MatrixXd jac_z_;        // 3N x 2N residual Jacobian in (v, w) per step
  Eigen::MatrixXd jac_u_;        // 3N x 2N residual Jacobian in (l, r) per step
  Eigen::MatrixXd hess_z_;       // 2N x 2N rollout-curvature term in (v, w)
  Eigen::MatrixXd hess_u_;       // 2N x 2N full Hessian in (l, r)
  bool hessian_cached_ = false;
};

}  // namespace kerf::executor::mpc_detail
