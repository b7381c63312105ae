// The MPC's objective in condensed (single-shooting) form: a function of the 2N wheel speeds
// alone, the states being the RK4 rollout from the start pose. Value, gradient and the exact
// Hessian (including the second derivatives of the rollout), evaluated by hand.
//
// Cost, for k = 1..N with e_k the predicted pose after step k minus reference step k-1:
//   along_k^2 * w_along + cross_k^2 * w_cross + dtheta_k^2 * w_heading
//   + w_input * |u_{k-1} - feed-forward_{k-1}|^2 + w_rate * |u_{k-1} - u_{k-2}|^2,
// where along and cross are the position error rotated into the reference heading, u the
// wheel speeds (mm/s) and u_{-1} the command in force before the horizon.
//
// How to use it: construct with the horizon and model, set_problem() once per solve, then
// call value(), gradient(), hessian() at any x. The variables are x = (a0, b0, a1, b1, ...),
// mapped to each step's wheel speeds by the constructor's 2x2 `input_map` T:
// (l_j, r_j) = T (a_j, b_j); with the identity, x is the wheel speeds themselves (mm/s).
// The rollout and its Jacobian are cached for the last x, so the three calls at one x cost
// one rollout.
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
  CondensedCost(int horizon, double step_s, double wheel_base_mm, const MpcWeights& weights,
                const Eigen::Matrix2d& input_map = Eigen::Matrix2d::Identity());

  // `start` is the pose at the start of step 0; `reference` has `horizon` steps;
  // `previous` is the command in force before step 0 (for the rate term).
  void set_problem(const StateXyt& start, std::span<const ReferenceStep> reference,
                   const WheelSpeeds& previous = {});

  int variables() const { return 2 * horizon_; }
  // Entries of the Hessian's lower triangle, row by row: (0,0), (1,0), (1,1), (2,0), ...
  int hessian_entries() const { return variables() * (variables() + 1) / 2; }
  void hessian_structure(int* rows, int* cols) const;

  double value(const double* x);
  void gradient(const double* x, double* grad);
  // obj_factor times the Hessian, in hessian_structure()'s order.
  void hessian(const double* x, double obj_factor, double* values);

  // The predicted states after steps 1..N for variables x.
  std::vector<StateXyt> rollout(const double* x);

 private:
  void evaluate(const double* x);
  void rollout_and_residuals();
  void residual_jacobian();
  void rollout_hessian();

  int horizon_;
  double h_;
  double d_;
  MpcWeights weights_;
  WheelSpeeds previous_;
  Eigen::Matrix2d input_map_;  // T: (l, r) = T (a, b)
  Eigen::Matrix2d z_map_;      // (v, w) = z_map_ (a, b)
  StateXyt start_;
  std::vector<ReferenceStep> ref_;

  // Cache for the last u.
  bool cached_ = false;
  Eigen::VectorXd x_;            // 2N variables
  Eigen::VectorXd u_;            // 2N wheel speeds
  Eigen::VectorXd v_, w_;        // N forward and turn speeds
  std::vector<StateXyt> state_;  // N + 1 states, state_[0] = start
  std::vector<Rk4Terms> terms_;  // N steps
  Eigen::VectorXd residual_;     // 3N: sqrt(weight) * (along, cross, heading) per step
  Eigen::MatrixXd jac_z_;        // 3N x 2N residual Jacobian in (v, w) per step
  Eigen::MatrixXd jac_x_;        // 3N x 2N residual Jacobian in the variables
  Eigen::MatrixXd hess_z_;       // 2N x 2N rollout-curvature term in (v, w)
  Eigen::MatrixXd hess_x_;       // 2N x 2N full Hessian in the variables
  bool hessian_cached_ = false;
};

}  // namespace kerf::executor::mpc_detail
