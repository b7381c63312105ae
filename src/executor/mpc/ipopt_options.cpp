#include "executor/mpc/ipopt_options.hpp"

#include <stdexcept>
#include <string>

namespace kerf::executor::mpc_detail {

namespace {

// Convergence tolerance on Ipopt's scaled optimality error. The cost is in mm^2-like units
// of order 1 per step near the reference; 1e-6 is far finer than the 1 mm/s command
// resolution, and tighter values only add iterations.
constexpr double kTol = 1e-6;
// Barrier parameter of a warm start: the shifted solution is close to the new optimum, so the
// barrier starts small (measured: fewer iterations than Ipopt's default 0.1).
constexpr double kMuInitWarm = 1e-4;
// ... and of a cold start (from the feed-forward): Ipopt's default.
constexpr double kMuInitCold = 1e-1;
// How far a warm start's variables and multipliers are pushed off their bounds; Ipopt's
// default of 1e-3 undoes much of a good warm start when a blade constraint is active.
constexpr double kWarmStartPush = 1e-6;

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
