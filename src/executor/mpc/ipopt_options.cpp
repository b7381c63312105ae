#include "executor/mpc/ipopt_options.hpp"

#include <stdexcept>
#include <string>

namespace kerf::executor::mpc_detail {

namespace {

// Convergence tolerance on Ipopt's optimality error. The cost's curvature in the input
// directions is at least about 2 x 0.003 per (mm/s)^2, so a gradient error of 1e-4 moves the
// optimum by well under 0.1 mm/s, a tenth of the Open Interface's command resolution.
constexpr double kTol = 1e-4;
// Barrier parameter of a warm start: the shifted solution is close to the new optimum, so the
// barrier starts small (measured: 1e-5 converges in about one iteration on a steady path,
// Ipopt's default 0.1 in four to five).
constexpr double kMuInitWarm = 1e-5;
// ... and of a cold start (from the feed-forward): Ipopt's default.
constexpr double kMuInitCold = 1e-1;
// How far a warm start's variables and multipliers are pushed off their bounds; Ipopt's
// default of 1e-3 undoes part of a good warm start when a blade limit is active (measured:
// 1e-5 saves about 0.1 iteration per solve over 1e-4, 1e-6 no more).
constexpr double kWarmStartPush = 1e-5;
// MUMPS allocates this percentage more workspace than its analysis estimates. Ipopt's
// default (1000) makes every solve allocate and touch megabytes that the dense 2N x 2N
// system never uses; 5 % halved the solve time.
constexpr int kMumpsMemPercent = 5;

void set(Ipopt::OptionsList& o, const std::string& name, const std::string& value) {
  if (!o.SetStringValue(name, value)) throw std::logic_error("Ipopt option " + name);
}
void set(Ipopt::OptionsList& o, const std::string& name, double value) {
  if (!o.SetNumericValue(name, value)) throw std::logic_error("Ipopt option " + name);
}
void set(Ipopt::OptionsList& o, const std::string& name, int value) {
  if (!o.SetIntegerValue(name, value)) throw std::logic_error("Ipopt option " + name);
}

}  // namespace

void set_fixed_options(Ipopt::IpoptApplication& app, int max_iterations) {
  Ipopt::OptionsList& o = *app.Options();
  set(o, "print_level", 0);
  set(o, "sb", "yes");  // no banner
  set(o, "hessian_approximation", "exact");
  set(o, "mu_strategy", "monotone");
  set(o, "tol", kTol);
  set(o, "max_iter", max_iterations);
  set(o, "mumps_mem_percent", kMumpsMemPercent);
  // The weights are chosen for this problem's units; Ipopt's gradient-based scaling would
  // only change the tolerance's meaning from solve to solve.
  set(o, "nlp_scaling_method", "none");
  // Each MUMPS call costs more in its own bookkeeping than in arithmetic on a system this
  // small; iterative refinement only when the residual asks for it.
  set(o, "min_refinement_steps", 0);
  set(o, "warm_start_bound_push", kWarmStartPush);
  set(o, "warm_start_bound_frac", kWarmStartPush);
  set(o, "warm_start_slack_bound_push", kWarmStartPush);
  set(o, "warm_start_slack_bound_frac", kWarmStartPush);
  set(o, "warm_start_mult_bound_push", kWarmStartPush);
  // Ipopt 3.14 can skip its per-call timing (getrusage); 3.11 has no such option.
  if (Ipopt::IsValid(app.RegOptions()->GetOption("timing_statistics"))) {
    set(o, "timing_statistics", "no");
  }
}

void set_warm_start_options(Ipopt::IpoptApplication& app, bool warm, bool reoptimize) {
  Ipopt::OptionsList& o = *app.Options();
  set(o, "warm_start_init_point", warm ? "yes" : "no");
  set(o, "mu_init", warm ? kMuInitWarm : kMuInitCold);
  set(o, "warm_start_same_structure", reoptimize ? "yes" : "no");
}

}  // namespace kerf::executor::mpc_detail
