#include "executor/mpc/condensed_cost.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::executor::mpc_detail {

namespace {

// (v, w) = K (a, b) per step. Replaces each pair of columns (the v and w derivatives of
// step j) by the a and b derivatives: A <- A Kb, Kb the block diagonal of K.
void columns_to_variables(Eigen::MatrixXd& m, const Eigen::Matrix2d& k) {
  for (Eigen::Index j = 0; j + 1 < m.cols(); j += 2) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      const double dv = m(i, j), dw = m(i, j + 1);
      m(i, j) = k(0, 0) * dv + k(1, 0) * dw;
      m(i, j + 1) = k(0, 1) * dv + k(1, 1) * dw;
    }
  }
}

// The same on pairs of rows: A <- Kb^T A.
void rows_to_variables(Eigen::MatrixXd& m, const Eigen::Matrix2d& k) {
  for (Eigen::Index i = 0; i + 1 < m.rows(); i += 2) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const double dv = m(i, j), dw = m(i + 1, j);
      m(i, j) = k(0, 0) * dv + k(1, 0) * dw;
      m(i + 1, j) = k(0, 1) * dv + k(1, 1) * dw;
    }
  }
}

}  // namespace

CondensedCost::CondensedCost(int horizon, double step_s, double wheel_base_mm,
                             const MpcWeights& weights, const Eigen::Matrix2d& input_map)
    : horizon_(horizon),
      h_(step_s),
      d_(wheel_base_mm),
      weights_(weights),
      input_map_(input_map),
      z_map_((Eigen::Matrix2d() << 0.5, 0.5, -1.0 / wheel_base_mm, 1.0 / wheel_base_mm).finished() *
             input_map),
      ref_(static_cast<std::size_t>(horizon)),
      x_(2 * horizon),
      u_(2 * horizon),
      v_(horizon),
      w_(horizon),
      state_(static_cast<std::size_t>(horizon) + 1),
      terms_(static_cast<std::size_t>(horizon)),
      residual_(3 * horizon),
      jac_z_(3 * horizon, 2 * horizon),
      jac_x_(3 * horizon, 2 * horizon),
      hess_z_(2 * horizon, 2 * horizon),
      hess_x_(2 * horizon, 2 * horizon) {}

void CondensedCost::set_problem(const StateXyt& start, std::span<const ReferenceStep> reference,
                                const WheelSpeeds& previous) {
  start_ = start;
  previous_ = previous;
  std::copy(reference.begin(), reference.end(), ref_.begin());
  cached_ = false;
  hessian_cached_ = false;
}

void CondensedCost::hessian_structure(int* rows, int* cols) const {
  int idx = 0;
  for (int i = 0; i < variables(); ++i) {
    for (int j = 0; j <= i; ++j) {
      rows[idx] = i;
      cols[idx] = j;
      ++idx;
    }
  }
}

void CondensedCost::evaluate(const double* x) {
  const Eigen::Map<const Eigen::VectorXd> xx(x, variables());
  if (cached_ && xx == x_) return;
  x_ = xx;
  for (int j = 0; j < horizon_; ++j) u_.segment<2>(2 * j) = input_map_ * x_.segment<2>(2 * j);
  rollout_and_residuals();
  residual_jacobian();
  cached_ = true;
  hessian_cached_ = false;
}

void CondensedCost::rollout_and_residuals() {
  const double sa = std::sqrt(weights_.along_track);
  const double sc = std::sqrt(weights_.cross_track);
  const double sh = std::sqrt(weights_.heading);
  const double p = h_ / 6.0;
  state_[0] = start_;
  for (int j = 0; j < horizon_; ++j) {
    const double l = u_[2 * j], r = u_[2 * j + 1];
    v_[j] = 0.5 * (l + r);
    w_[j] = (r - l) / d_;
    const auto ju = static_cast<std::size_t>(j);
    const StateXyt& s = state_[ju];
    const Rk4Terms& t = terms_[ju] = rk4_terms(s.theta, w_[j], h_);
    state_[ju + 1] = {s.x + p * v_[j] * t.c, s.y + p * v_[j] * t.s, s.theta + h_ * w_[j]};

    const Pose2& ref = ref_[ju].pose;
    const StateXyt& e = state_[ju + 1];
    const double dx = e.x - ref.x, dy = e.y - ref.y;
    const double ca = std::cos(ref.theta), sn = std::sin(ref.theta);
    residual_[3 * j] = sa * (ca * dx + sn * dy);
    residual_[3 * j + 1] = sc * (-sn * dx + ca * dy);
    residual_[3 * j + 2] = sh * (e.theta - ref.theta);
  }
}

void CondensedCost::residual_jacobian() {
  const double sa = std::sqrt(weights_.along_track);
  const double sc = std::sqrt(weights_.cross_track);
  const double sh = std::sqrt(weights_.heading);
  const double p = h_ / 6.0;
  jac_z_.setZero();
  for (int k = 1; k <= horizon_; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const double ca = std::cos(ref_[ku - 1].pose.theta), sn = std::sin(ref_[ku - 1].pose.theta);
    const int row = 3 * (k - 1);
    for (int j = 0; j < k; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      const Rk4Terms& t = terms_[ju];
      const double dx_dv = p * t.c, dy_dv = p * t.s;
      // A turn at step j also rotates every later step's displacement (x_k - x_{j+1}).
      const double dx_dw = p * v_[j] * t.c_w - h_ * (state_[ku].y - state_[ju + 1].y);
      const double dy_dw = p * v_[j] * t.s_w + h_ * (state_[ku].x - state_[ju + 1].x);
      jac_z_(row, 2 * j) = sa * (ca * dx_dv + sn * dy_dv);
      jac_z_(row + 1, 2 * j) = sc * (-sn * dx_dv + ca * dy_dv);
      jac_z_(row, 2 * j + 1) = sa * (ca * dx_dw + sn * dy_dw);
      jac_z_(row + 1, 2 * j + 1) = sc * (-sn * dx_dw + ca * dy_dw);
      jac_z_(row + 2, 2 * j + 1) = sh * h_;
    }
  }
  jac_x_ = jac_z_;
  columns_to_variables(jac_x_, z_map_);
}

// hess_z_ = sum over steps j of the Hessian of lambda_j . (x, y displacement of step j), where
// lambda_j is the cost's gradient with respect to the positions after step j, summed over
// the later steps. The displacement of step j depends on v_j, w_j and theta_j, and theta_j is
// h times the sum of the earlier w, so its theta derivatives spread over all earlier w_i.
void CondensedCost::rollout_hessian() {
  const double sa = std::sqrt(weights_.along_track);
  const double sc = std::sqrt(weights_.cross_track);
  const double p = h_ / 6.0;
  hess_z_.setZero();
  double lx = 0.0, ly = 0.0;
  double theta_theta_suffix = 0.0;  // sum of the theta-theta terms of steps > j
  for (int j = horizon_ - 1; j >= 0; --j) {
    const auto ju = static_cast<std::size_t>(j);
    // Gradient of the cost with respect to the position after step j + 1.
    const double ca = std::cos(ref_[ju].pose.theta), sn = std::sin(ref_[ju].pose.theta);
    const double ga = 2.0 * sa * residual_[3 * j], gc = 2.0 * sc * residual_[3 * j + 1];
    lx += ga * ca - gc * sn;
    ly += ga * sn + gc * ca;

    const Rk4Terms& t = terms_[ju];
    const double t_vw = p * (lx * t.c_w + ly * t.s_w);
    const double t_vt = p * (-lx * t.s + ly * t.c);
    const double t_ww = p * v_[j] * (lx * t.c_ww + ly * t.s_ww);
    const double t_wt = p * v_[j] * (lx * t.c_wt + ly * t.s_wt);
    const double t_tt = -p * v_[j] * (lx * t.c + ly * t.s);

    const int vj = 2 * j, wj = 2 * j + 1;
    hess_z_(vj, wj) += t_vw;
    hess_z_(wj, vj) += t_vw;
    hess_z_(wj, wj) += t_ww;
    for (int i = 0; i < j; ++i) {
      const int wi = 2 * i + 1;
      hess_z_(vj, wi) += h_ * t_vt;
      hess_z_(wi, vj) += h_ * t_vt;
      hess_z_(wj, wi) += h_ * t_wt;
      hess_z_(wi, wj) += h_ * t_wt;
    }
    // Pairs (w_i, w_i') with max(i, i') = j get the theta-theta terms of all steps after j.
    const double tt = h_ * h_ * theta_theta_suffix;
    for (int i = 0; i <= j; ++i) {
      const int wi = 2 * i + 1;
      hess_z_(wj, wi) += tt;
      if (i != j) hess_z_(wi, wj) += tt;
    }
    theta_theta_suffix += t_tt;
  }
  hess_x_ = hess_z_;
  columns_to_variables(hess_x_, z_map_);
  rows_to_variables(hess_x_, z_map_);
  hess_x_.noalias() += 2.0 * jac_x_.transpose() * jac_x_;
  const Eigen::Matrix2d input_block = 2.0 * weights_.input * input_map_.transpose() * input_map_;
  for (int j = 0; j < horizon_; ++j) hess_x_.block<2, 2>(2 * j, 2 * j) += input_block;
  const Eigen::Matrix2d rate_block = 2.0 * weights_.rate * input_map_.transpose() * input_map_;
  for (int j = 0; j < horizon_; ++j) {
    hess_x_.block<2, 2>(2 * j, 2 * j) += (j + 1 < horizon_ ? 2.0 : 1.0) * rate_block;
    if (j > 0) {
      hess_x_.block<2, 2>(2 * j, 2 * j - 2) -= rate_block;
      hess_x_.block<2, 2>(2 * j - 2, 2 * j) -= rate_block;
    }
  }
  hessian_cached_ = true;
}

double CondensedCost::value(const double* x) {
  evaluate(x);
  double input = 0.0, rate = 0.0;
  Eigen::Vector2d before(previous_.left, previous_.right);
  for (int j = 0; j < horizon_; ++j) {
    const WheelSpeeds& ff = ref_[static_cast<std::size_t>(j)].ff;
    const double dl = u_[2 * j] - ff.left, dr = u_[2 * j + 1] - ff.right;
    input += dl * dl + dr * dr;
    rate += (u_.segment<2>(2 * j) - before).squaredNorm();
    before = u_.segment<2>(2 * j);
  }
  return residual_.squaredNorm() + weights_.input * input + weights_.rate * rate;
}

void CondensedCost::gradient(const double* x, double* grad) {
  evaluate(x);
  Eigen::Map<Eigen::VectorXd> g(grad, variables());
  g.noalias() = 2.0 * jac_x_.transpose() * residual_;
  for (int j = 0; j < horizon_; ++j) {
    const WheelSpeeds& ff = ref_[static_cast<std::size_t>(j)].ff;
    const Eigen::Vector2d du(u_[2 * j] - ff.left, u_[2 * j + 1] - ff.right);
    g.segment<2>(2 * j) += 2.0 * weights_.input * input_map_.transpose() * du;
    const Eigen::Vector2d before =
        j == 0 ? Eigen::Vector2d(previous_.left, previous_.right) : u_.segment<2>(2 * j - 2);
    Eigen::Vector2d drate = u_.segment<2>(2 * j) - before;
    if (j + 1 < horizon_) drate -= u_.segment<2>(2 * j + 2) - u_.segment<2>(2 * j);
    g.segment<2>(2 * j) += 2.0 * weights_.rate * input_map_.transpose() * drate;
  }
}

void CondensedCost::hessian(const double* x, double obj_factor, double* values) {
  evaluate(x);
  if (!hessian_cached_) rollout_hessian();
  int idx = 0;
  for (int i = 0; i < variables(); ++i) {
    for (int j = 0; j <= i; ++j) values[idx++] = obj_factor * hess_x_(i, j);
  }
}

std::vector<StateXyt> CondensedCost::rollout(const double* x) {
  evaluate(x);
  return {state_.begin() + 1, state_.end()};
}

}  // namespace kerf::executor::mpc_detail
