// kerf-run's MPC solve time in a realistic warm-started sequence: closed loop on the ideal
// model around a circle of radius 120 mm at 26.6 mm/s (the paper's test cut), with the
// simulator's pose noise (1 mm on x and y, 0.005 rad on the heading), at horizons of 10, 20
// and 40 steps of 0.05 s. One benchmark iteration is one control period; only the solve is
// timed (manual time). Counters: p50_ms and p99_ms of the solves' wall times in the run,
// cpu_p50_ms and cpu_p99_ms of their thread CPU times (on a shared machine the wall-time
// tail also holds the other processes' time slices; the CPU times do not), the mean Ipopt
// iterations per solve, failed solves, and the radial error at the end (mm). Quote the
// medians over repetitions (./scripts/bench).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <random>
#include <vector>

#include "executor/mpc/mpc.hpp"
#include "tests/mpc/reference_paths.hpp"

namespace {

using kerf::executor::MpcConfig;
using kerf::executor::MpcController;
using kerf::executor::MpcStatus;
using kerf::executor::Pose2;
using namespace kerf::test::mpc;

constexpr double kRadius = 120.0;      // mm, the paper's circle
// The paper's robot cut that circle, so its blade turned tighter than 120 mm; 90 mm is the
// closed-loop tests' choice too.
constexpr double kRmin = 90.0;
constexpr double kSigmaXyMm = 1.0;     // kerf-sim's default pose noise
constexpr double kSigmaTheta = 0.005;  // rad, ditto
constexpr double kStartOffMm = 2.0;    // starts a little outside the circle
// Solves per run: 2000 periods of 0.05 s are 100 s, 3.5 times round the circle, enough
// for a p99 to rest on 20 solves.
constexpr int kSolves = 2000;

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[i];
}

void BM_MpcSolveCircle(benchmark::State& state) {
  MpcConfig config;
  config.horizon = static_cast<int>(state.range(0));
  config.rmin = kRmin;
  MpcController mpc(config);
  const Path path = circle_path(kRadius);
  std::mt19937 rng(20240611u);
  std::normal_distribution<double> noise(0.0, 1.0);
  Pose2 pose{kRadius + kStartOffMm, 0.0, 0.5 * std::numbers::pi};
  std::vector<double> solve_ms, cpu_ms;
  solve_ms.reserve(kSolves);
  cpu_ms.reserve(kSolves);
  long iterations = 0, failed = 0;
  int period = 0;
  for (auto _ : state) {
    const double t = period++ * config.step;
    const auto ref = horizon(path, t, config.horizon, config.step);
    const Pose2 seen{pose.x + kSigmaXyMm * noise(rng), pose.y + kSigmaXyMm * noise(rng),
                     pose.theta + kSigmaTheta * noise(rng)};
    const double cpu0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    const auto result = mpc.solve(seen, ref);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu_ms.push_back(thread_cpu_ms() - cpu0);
    state.SetIterationTime(seconds);
    solve_ms.push_back(1e3 * seconds);
    iterations += result.iterations;
    if (result.status != MpcStatus::Solved) ++failed;
    pose = step_exact(pose, result.status == MpcStatus::Solved ? result.u[0] : ref[0].ff,
                      config.step);
  }
  state.counters["p50_ms"] = percentile(solve_ms, 0.50);
  state.counters["p99_ms"] = percentile(solve_ms, 0.99);
  state.counters["cpu_p50_ms"] = percentile(cpu_ms, 0.50);
  state.counters["cpu_p99_ms"] = percentile(cpu_ms, 0.99);
  state.counters["iterations"] =
      static_cast<double>(iterations) / static_cast<double>(solve_ms.size());
  state.counters["failed"] = static_cast<double>(failed);
  state.counters["radial_error_end_mm"] = std::abs(std::hypot(pose.x, pose.y) - kRadius);
}

BENCHMARK(BM_MpcSolveCircle)
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->Iterations(kSolves)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
