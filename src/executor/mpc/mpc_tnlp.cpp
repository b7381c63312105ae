#include "executor/mpc/mpc_tnlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kerf::executor::mpc_detail {

using Ipopt::Index;
using Ipopt::Number;

MpcTnlp::MpcTnlp(CondensedCost& cost, double box_limit)
    : cost_(cost),
      box_(box_limit),
      n_(cost.variables()),
      motions_(static_cast<std::size_t>(cost.variables() / 2), Motion::Forward),
      x_(static_cast<std::size_t>(n_), 0.0),
      z_l_(static_cast<std::size_t>(n_), 0.0),
      z_u_(static_cast<std::size_t>(n_), 0.0) {}

void MpcTnlp::set_motions(const std::vector<Motion>& motions) { motions_ = motions; }

void MpcTnlp::set_start(const std::vector<double>& x, const std::vector<double>* z_l,
                        const std::vector<double>* z_u) {
  start_x_ = x;
  finalized_ = false;
  have_multipliers_ = z_l != nullptr && z_u != nullptr;
  if (have_multipliers_) {
    start_z_l_ = *z_l;
    start_z_u_ = *z_u;
  }
}

void MpcTnlp::bounds(int step, double& lower, double& upper) const {
  switch (motions_[static_cast<std::size_t>(step)]) {
    case Motion::Forward:
      lower = 0.0;
      upper = box_;
      return;
    case Motion::Reverse:
      lower = -box_;
      upper = 0.0;
      return;
    case Motion::Stopped:
      break;
  }
  lower = -kStoppedBound;
  upper = kStoppedBound;
}

bool MpcTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                           IndexStyleEnum& index_style) {
  n = n_;
  m = 0;
  nnz_jac_g = 0;
  nnz_h_lag = cost_.hessian_entries();
  index_style = C_STYLE;
  return true;
}

bool MpcTnlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) {
  for (Index i = 0; i < n; ++i) bounds(i / 2, x_l[i], x_u[i]);
  return true;
}

bool MpcTnlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L,
                                 Number* z_U, Index, bool, Number*) {
  if (init_x) std::copy(start_x_.begin(), start_x_.begin() + n, x);
  if (init_z) {
    if (!have_multipliers_) return false;
    std::copy(start_z_l_.begin(), start_z_l_.begin() + n, z_L);
    std::copy(start_z_u_.begin(), start_z_u_.begin() + n, z_U);
  }
  return true;
}

bool MpcTnlp::eval_f(Index, const Number* x, bool, Number& obj_value) {
  obj_value = cost_.value(x);
  return std::isfinite(obj_value);
}

bool MpcTnlp::eval_grad_f(Index, const Number* x, bool, Number* grad_f) {
  cost_.gradient(x, grad_f);
  return true;
}

// No constraint functions: the blade's limits are bounds in these coordinates.
bool MpcTnlp::eval_g(Index, const Number*, bool, Index, Number*) { return true; }

bool MpcTnlp::eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) {
  return true;
}

bool MpcTnlp::eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number*,
                     bool, Index, Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    cost_.hessian_structure(iRow, jCol);
  } else {
    cost_.hessian(x, obj_factor, values);
  }
  return true;
}

void MpcTnlp::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x,
                                const Number* z_L, const Number* z_U, Index, const Number*,
                                const Number*, Number, const Ipopt::IpoptData*,
                                Ipopt::IpoptCalculatedQuantities*) {
  std::copy(x, x + n, x_.begin());
  std::copy(z_L, z_L + n, z_l_.begin());
  std::copy(z_U, z_U + n, z_u_.begin());
  double worst = 0.0;
  for (Index i = 0; i < n; ++i) {
    double lower = 0.0, upper = 0.0;
    bounds(i / 2, lower, upper);
    if (!std::isfinite(x[i])) worst = std::numeric_limits<double>::infinity();
    worst = std::max({worst, lower - x[i], x[i] - upper});
  }
  max_violation_ = worst;
  finalized_ = true;
}

}  // namespace kerf::executor::mpc_detail
