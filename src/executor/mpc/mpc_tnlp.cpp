#include "executor/mpc/mpc_tnlp.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::executor::mpc_detail {

using Ipopt::Index;
using Ipopt::Number;

namespace {
// Ipopt's default nlp_upper_bound_inf is 1e19: anything above is "no bound".
constexpr double kNoBound = 2e19;
}  // namespace

MpcTnlp::MpcTnlp(CondensedCost& cost, double wheel_base_mm, double wheel_max_mm_s,
                 double rmin_mm)
    : cost_(cost),
      c_(wheel_base_mm / (2.0 * rmin_mm)),
      wheel_max_(wheel_max_mm_s),
      n_(cost.variables()),
      motions_(static_cast<std::size_t>(cost.variables() / 2), Motion::Forward),
      x_(static_cast<std::size_t>(n_), 0.0),
      z_l_(static_cast<std::size_t>(n_), 0.0),
      z_u_(static_cast<std::size_t>(n_), 0.0),
      lambda_(static_cast<std::size_t>(n_), 0.0) {}

void MpcTnlp::set_motions(const std::vector<Motion>& motions) { motions_ = motions; }

void MpcTnlp::set_start(const std::vector<double>& x, const std::vector<double>* z_l,
                        const std::vector<double>* z_u, const std::vector<double>* lambda) {
  start_x_ = x;
  have_multipliers_ = z_l != nullptr && z_u != nullptr && lambda != nullptr;
  if (have_multipliers_) {
    start_z_l_ = *z_l;
    start_z_u_ = *z_u;
    start_lambda_ = *lambda;
  }
}

double MpcTnlp::sigma(int step) const {
  return motions_[static_cast<std::size_t>(step)] == Motion::Reverse ? -1.0 : 1.0;
}

bool MpcTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                           IndexStyleEnum& index_style) {
  n = n_;
  m = n_;
  nnz_jac_g = 2 * n_;
  nnz_h_lag = cost_.hessian_entries();
  index_style = C_STYLE;
  return true;
}

bool MpcTnlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                              Number* g_u) {
  for (Index i = 0; i < n; ++i) {
    const bool stopped = motions_[static_cast<std::size_t>(i / 2)] == Motion::Stopped;
    const double bound = stopped ? kStoppedBound : wheel_max_;
    x_l[i] = -bound;
    x_u[i] = bound;
  }
  for (Index i = 0; i < m; ++i) {
    g_l[i] = -kNoBound;
    g_u[i] = 0.0;
  }
  return true;
}

bool MpcTnlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L,
                                 Number* z_U, Index m, bool init_lambda, Number* lambda) {
  if (init_x) std::copy(start_x_.begin(), start_x_.begin() + n, x);
  if (init_z) {
    if (!have_multipliers_) return false;
    std::copy(start_z_l_.begin(), start_z_l_.begin() + n, z_L);
    std::copy(start_z_u_.begin(), start_z_u_.begin() + n, z_U);
  }
  if (init_lambda) {
    if (!have_multipliers_) return false;
    std::copy(start_lambda_.begin(), start_lambda_.begin() + m, lambda);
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

bool MpcTnlp::eval_g(Index, const Number* x, bool, Index m, Number* g) {
  for (Index row = 0; row < m; row += 2) {
    const double l = x[row], r = x[row + 1];
    const double s = sigma(row / 2) * c_ * (r + l);
    g[row] = (r - l) - s;
    g[row + 1] = (l - r) - s;
  }
  return true;
}

bool MpcTnlp::eval_jac_g(Index, const Number*, bool, Index m, Index, Index* iRow, Index* jCol,
                         Number* values) {
  if (values == nullptr) {
    for (Index row = 0; row < m; ++row) {
      const Index first = row - row % 2;  // the step's l column
      iRow[2 * row] = row;
      jCol[2 * row] = first;
      iRow[2 * row + 1] = row;
      jCol[2 * row + 1] = first + 1;
    }
    return true;
  }
  for (Index row = 0; row < m; row += 2) {
    const double sc = sigma(row / 2) * c_;
    values[2 * row] = -1.0 - sc;      // d g_row / dl
    values[2 * row + 1] = 1.0 - sc;   // d g_row / dr
    values[2 * row + 2] = 1.0 - sc;   // d g_row+1 / dl
    values[2 * row + 3] = -1.0 - sc;  // d g_row+1 / dr
  }
  return true;
}

bool MpcTnlp::eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number*,
                     bool, Index, Index* iRow, Index* jCol, Number* values) {
  // The constraints are linear: only the objective has curvature.
  if (values == nullptr) {
    cost_.hessian_structure(iRow, jCol);
  } else {
    cost_.hessian(x, obj_factor, values);
  }
  return true;
}

void MpcTnlp::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x,
                                const Number* z_L, const Number* z_U, Index m, const Number* g,
                                const Number* lambda, Number, const Ipopt::IpoptData*,
                                Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  std::copy(x, x + n, x_.begin());
  std::copy(z_L, z_L + n, z_l_.begin());
  std::copy(z_U, z_U + n, z_u_.begin());
  std::copy(lambda, lambda + m, lambda_.begin());
  double worst = 0.0;
  for (Index i = 0; i < n; ++i) {
    const bool stopped = motions_[static_cast<std::size_t>(i / 2)] == Motion::Stopped;
    const double bound = stopped ? kStoppedBound : wheel_max_;
    worst = std::max(worst, std::abs(x[i]) - bound);
  }
  for (Index i = 0; i < m; ++i) worst = std::max(worst, g[i]);
  max_violation_ = std::isfinite(worst) ? worst : kNoBound;
}

}  // namespace kerf::executor::mpc_detail
