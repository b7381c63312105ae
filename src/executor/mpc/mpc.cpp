// MpcController: validates the input, builds the warm start, runs Ipopt on MpcTnlp and maps
// its outcome onto MpcResult.
//
// Formulation: condensed (single shooting). The 2N variables are each step's wheel speeds in
// blade coordinates (blade_coordinates.hpp), where the blade's limits are plain bounds, so
// the NLP has no constraint functions; the objective's exact dense Hessian comes from
// CondensedCost. Why condensed: measured in the same closed loop with the same options, a
// multiple-shooting form (5N variables, 3N dynamics equalities, sparse Hessian) took more
// Ipopt iterations from the same warm start (2.75 against 2.07 at N = 20) and about 1.6 times
// the solve time, which Ipopt 3.11's per-iteration bookkeeping, not arithmetic, dominates.
// docs/controller.md has the figures.
#include "executor/mpc/mpc.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "executor/mpc/blade_coordinates.hpp"
#include "executor/mpc/condensed_cost.hpp"
#include "executor/mpc/ipopt_options.hpp"
#include "executor/mpc/mpc_tnlp.hpp"
#include "executor/mpc/wheel_projection.hpp"

namespace kerf::executor {

using mpc_detail::CondensedCost;
using mpc_detail::MpcTnlp;

namespace {

// An iterate Ipopt stopped on (iteration limit, tiny steps) is used when no bound is
// violated by more than this (in blade coordinates, about mm/s); project_wheels() then
// removes what is left, far below the Open Interface's 1 mm/s command resolution.
constexpr double kAcceptViolation = 1e-3;

void validate(const MpcConfig& c) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (c.horizon < 1) throw std::invalid_argument("MpcConfig: horizon must be at least 1");
  if (!positive(c.step)) throw std::invalid_argument("MpcConfig: step must be > 0 s");
  if (!positive(c.wheel_base)) throw std::invalid_argument("MpcConfig: wheel_base must be > 0");
  if (!positive(c.wheel_max)) throw std::invalid_argument("MpcConfig: wheel_max must be > 0");
  if (!positive(c.rmin)) throw std::invalid_argument("MpcConfig: rmin must be > 0");
  if (c.max_iterations < 1) throw std::invalid_argument("MpcConfig: max_iterations must be >= 1");
  const MpcWeights& w = c.weights;
  if (!non_negative(w.cross_track) || !non_negative(w.along_track) || !non_negative(w.heading) ||
      !non_negative(w.input) || !non_negative(w.rate)) {
    throw std::invalid_argument("MpcConfig: weights must be finite and >= 0");
  }
}

bool finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

void validate(const Pose2& now, std::span<const ReferenceStep> reference, int horizon) {
  if (static_cast<long>(reference.size()) != horizon) {
    throw std::invalid_argument("MpcController::solve: reference has " +
                                std::to_string(reference.size()) + " steps, the horizon is " +
                                std::to_string(horizon));
  }
  if (!finite(now)) throw std::invalid_argument("MpcController::solve: the pose is not finite");
  for (std::size_t k = 0; k < reference.size(); ++k) {
    const ReferenceStep& r = reference[k];
    if (!finite(r.pose) || !std::isfinite(r.ff.left) || !std::isfinite(r.ff.right)) {
      throw std::invalid_argument("MpcController::solve: reference step " + std::to_string(k) +
                                  " is not finite");
    }
  }
}

bool usable(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Feasible_Point_Found:
    case Ipopt::Maximum_CpuTime_Exceeded:
      return true;
    default:
      return false;
  }
}

}  // namespace

struct MpcController::Impl {
  explicit Impl(const MpcConfig& c)
      : config(c),
        blade{c.wheel_base / (2.0 * c.rmin)},
        cost(c.horizon, c.step, c.wheel_base, c.weights, blade.to_wheels()),
        tnlp(new MpcTnlp(cost, blade.box_limit(c.wheel_max))),
        app(IpoptApplicationFactory()) {
    std::istringstream no_options_file;  // never read an ipopt.opt from the working directory
    mpc_detail::set_fixed_options(*app, c.max_iterations);
    if (app->Initialize(no_options_file) != Ipopt::Solve_Succeeded) {
      throw std::runtime_error("MpcController: Ipopt did not initialise");
    }
  }

  MpcResult solve(const Pose2& now, std::span<const ReferenceStep> reference);
  void warm_start(std::span<const ReferenceStep> reference);
  Ipopt::ApplicationReturnStatus run_ipopt();
  void keep_solution();

  MpcConfig config;
  mpc_detail::BladeCoordinates blade;
  CondensedCost cost;
  Ipopt::SmartPtr<MpcTnlp> tnlp;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool optimized_once = false;  // ReOptimizeTNLP needs one OptimizeTNLP that factorised
  bool have_previous = false;   // prev_* hold the last usable solution
  std::vector<Motion> motions, prev_motions;
  std::vector<double> prev_x, prev_zl, prev_zu;  // in blade coordinates
};

// The starting point: the previous solution shifted one step on where the step's motion is
// unchanged, the feed-forward elsewhere (and everywhere on a cold start). The multipliers
// shift with it; a step that takes the feed-forward starts with zero multipliers, which
// Ipopt's warm_start_mult_bound_push lifts off the bound.
void MpcController::Impl::warm_start(std::span<const ReferenceStep> reference) {
  const std::size_t n = reference.size();
  std::vector<double> x(2 * n), zl(2 * n, 0.0), zu(2 * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const bool shift = have_previous && k + 1 < n && prev_motions[k + 1] == motions[k];
    if (shift) {
      for (std::size_t i = 0; i < 2; ++i) {
        x[2 * k + i] = prev_x[2 * k + 2 + i];
        zl[2 * k + i] = prev_zl[2 * k + 2 + i];
        zu[2 * k + i] = prev_zu[2 * k + 2 + i];
      }
    } else {
      const WheelSpeeds u = mpc_detail::project_wheels(reference[k].ff, motions[k], blade.c,
                                                       config.wheel_max);
      const Eigen::Vector2d ab = blade.from_wheels(u);
      x[2 * k] = ab[0];
      x[2 * k + 1] = ab[1];
    }
  }
  tnlp->set_start(x, have_previous ? &zl : nullptr, have_previous ? &zu : nullptr);
  mpc_detail::set_warm_start_options(*app, have_previous, optimized_once);
}

Ipopt::ApplicationReturnStatus MpcController::Impl::run_ipopt() {
  try {
    const Ipopt::SmartPtr<Ipopt::TNLP> problem(Ipopt::GetRawPtr(tnlp));
    const auto status = optimized_once ? app->ReOptimizeTNLP(problem) : app->OptimizeTNLP(problem);
    // A solve that took no iteration (the start was already optimal, e.g. at rest on a stop)
    // never factorised the system, and every ReOptimizeTNLP after it throws
    // INVALID_WARMSTART: a run that began on a stop failed every solve that way.
    const auto stats = app->Statistics();
    if (Ipopt::IsValid(stats) && stats->IterationCount() > 0) optimized_once = true;
    if (status == Ipopt::Unrecoverable_Exception) optimized_once = false;
    return status;
  } catch (...) {
    // Ipopt reports its own exceptions as statuses; anything else is a failed solve too.
    return Ipopt::NonIpopt_Exception_Thrown;
  }
}

void MpcController::Impl::keep_solution() {
  prev_x = tnlp->solution();
  prev_zl = tnlp->z_l();
  prev_zu = tnlp->z_u();
  prev_motions = motions;
  have_previous = true;
}

MpcResult MpcController::Impl::solve(const Pose2& now, std::span<const ReferenceStep> reference) {
  validate(now, reference, config.horizon);
  const auto t0 = std::chrono::steady_clock::now();
  // Bring the heading onto the reference's branch: the model is invariant under whole turns.
  constexpr double kTurn = 2.0 * std::numbers::pi;
  const double turns = std::round((now.theta - reference[0].pose.theta) / kTurn);
  const WheelSpeeds previous = have_previous ? blade.wheels(prev_x[0], prev_x[1]) : reference[0].ff;
  cost.set_problem({now.x, now.y, now.theta - turns * kTurn}, reference, previous);
  motions.resize(reference.size());
  for (std::size_t k = 0; k < reference.size(); ++k) motions[k] = reference[k].motion;
  tnlp->set_motions(motions);
  warm_start(reference);

  const Ipopt::ApplicationReturnStatus status = run_ipopt();
  MpcResult result;
  const auto stats = app->Statistics();
  result.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
  const std::vector<double>& x = tnlp->solution();
  // max_violation() is infinite if an entry is not finite.
  const bool ok =
      usable(status) && tnlp->finalized() && tnlp->max_violation() <= kAcceptViolation;
  if (ok) {
    keep_solution();
    result.status = MpcStatus::Solved;
    result.u.resize(reference.size());
    for (std::size_t k = 0; k < reference.size(); ++k) {
      result.u[k] = mpc_detail::project_wheels(blade.wheels(x[2 * k], x[2 * k + 1]), motions[k],
                                               blade.c, config.wheel_max);
    }
  } else {
    have_previous = false;  // the next solve starts cold from the feed-forward
    result.status = MpcStatus::Failed;
    result.u.resize(reference.size());
    for (std::size_t k = 0; k < reference.size(); ++k) result.u[k] = reference[k].ff;
  }
  result.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

MpcController::MpcController(const MpcConfig& config) {
  validate(config);
  impl_ = std::make_unique<Impl>(config);
}

MpcController::~MpcController() = default;

MpcResult MpcController::solve(const Pose2& now, std::span<const ReferenceStep> reference) {
  return impl_->solve(now, reference);
}

void MpcController::reset() { impl_->have_previous = false; }

const MpcConfig& MpcController::config() const { return impl_->config; }

}  // namespace kerf::executor
