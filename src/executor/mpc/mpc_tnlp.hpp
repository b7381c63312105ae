// The MPC as an Ipopt TNLP in condensed form with bounds only: 2N variables (a_j, b_j) per
// step (blade_coordinates.hpp), the objective of CondensedCost, no constraint functions.
//
// Per step: Forward 0 <= a, b <= A; Reverse -A <= a, b <= 0, A = box_limit(wheel_max): that
// is |curvature| <= 1/Rmin, v >= 0 (or <= 0) and |l|, |r| <= wheel_max. On Stopped steps
// |a|, |b| <= kStoppedBound instead of exactly zero, so that the problem's structure (which
// bounds are finite, no fixed variables) is the same at every solve and Ipopt can keep its
// spaces between solves (warm_start_same_structure). The controller sets Stopped steps'
// outputs to exactly zero afterwards.
//
// How to use it: construct with the cost (which it does not own, and whose input map must be
// BladeCoordinates::to_wheels()); per solve call set_motions() and set_start(), then let
// Ipopt optimise; read solution() and its bound multipliers.
// It does NOT build or configure the Ipopt application (MpcController does).
#pragma once

#include <IpTNLP.hpp>

#include <vector>

#include "executor/mpc/condensed_cost.hpp"
#include "executor/mpc/mpc.hpp"

namespace kerf::executor::mpc_detail {

// Stopped steps bound a and b to +-this: far below any command resolution (1 mm/s), wide
// enough for an interior-point method to have an interior.
inline constexpr double kStoppedBound = 1e-6;

class MpcTnlp : public Ipopt::TNLP {
 public:
  // box_limit: the bound A on |a|, |b| (BladeCoordinates::box_limit).
  MpcTnlp(CondensedCost& cost, double box_limit);

  // The motion of each step (N of them).
  void set_motions(const std::vector<Motion>& motions);
  // The starting point (2N) and, when warm multipliers are available, z_L and z_U (2N each).
  void set_start(const std::vector<double>& x, const std::vector<double>* z_l,
                 const std::vector<double>* z_u);

  // After a solve: the final iterate and its multipliers.
  const std::vector<double>& solution() const { return x_; }
  const std::vector<double>& z_l() const { return z_l_; }
  const std::vector<double>& z_u() const { return z_u_; }
  // Whether Ipopt handed back an iterate since set_start().
  bool finalized() const { return finalized_; }
  // Largest violation of a bound at the final iterate (same units as a, b).
  double max_violation() const { return max_violation_; }

  // Ipopt::TNLP
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda,
              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  void bounds(int step, double& lower, double& upper) const;

  CondensedCost& cost_;
  double box_;  // A
  int n_;       // 2N
  std::vector<Motion> motions_;
  std::vector<double> start_x_, start_z_l_, start_z_u_;
  bool have_multipliers_ = false;
  std::vector<double> x_, z_l_, z_u_;
  bool finalized_ = false;
  double max_violation_ = 0.0;
};

}  // namespace kerf::executor::mpc_detail
