// kerf diff on a long run: 10^6 log rows (a 14-hour run at 20 Hz) against a 10^5-row plan
// (one row every 0.5 s), target <= 2 s. The plan is 106 laps of one circle, the hardest case
// for the matcher's window (every lap lies on the last), each lap a section of its own; the
// log follows it with 1 mm of pose noise. "Compute" times matching and figures on data in memory; "ReadAndCompute" adds
// reading both files, as `kerf diff` does.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "diff/figures.hpp"
#include "diff/log.hpp"
#include "diff/match.hpp"
#include "formats/trajectory.hpp"
#include "tests/diff/synthetic.hpp"

namespace {

namespace td = kerf::test::diff;

constexpr double kFeed = 26.6;         // mm/s, the paper's robot
constexpr double kPlanDt = 0.5;        // s: 10^5 rows over 14 hours
constexpr size_t kPlanRows = 100000;
constexpr size_t kLogRows = 1000000;
constexpr double kRadius = 2000.0;     // mm; 106 laps of 12.6 m
constexpr double kNoiseMm = 1.0;

struct Data {
  td::TempDir dir{"bench"};  // removed when the program ends
  std::string plan_file, log_file;
  kerf::formats::Trajectory plan;
  kerf::diff::Log log;
};

void fill(Data& out) {
  // Half a step past kPlanRows - 1 steps, so rounding cannot add or drop a row.
  const double length = kFeed * kPlanDt * (static_cast<double>(kPlanRows) - 0.5);
  out.plan = td::plan_along(td::circle(kRadius), 0.0, length / kRadius, kFeed, kPlanDt);
  // Every lap its own section, of kinds O C I S in turn, so the per-section and per-kind
  // figures are computed over groups of their own, as for a real plan.
  const double lap_rows = 2.0 * M_PI * kRadius / (kFeed * kPlanDt);
  for (size_t i = 0; i < out.plan.rows.size(); ++i) {
    const int lap = static_cast<int>(static_cast<double>(i) / lap_rows);
    out.plan.rows[i].section = lap;
    out.plan.rows[i].kind = "OCIS"[lap % 4];
  }
  const double duration = out.plan.rows.back().t;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, kNoiseMm);
  std::vector<td::SynthRow> rows(kLogRows);
  for (size_t i = 0; i < kLogRows; ++i) {
    const double t = duration * static_cast<double>(i) / static_cast<double>(kLogRows - 1);
    td::Pose p = td::plan_pose(out.plan, t);
    p.x += noise(rng);
    p.y += noise(rng);
    rows[i].t = t;
    rows[i].pose = p;
  }
  out.plan_file = (out.dir / "plan.traj.csv").string();
  out.log_file = (out.dir / "run.truth.csv").string();
  kerf::formats::write_trajectory(out.plan_file, out.plan);
  td::write_truth_log(out.log_file, rows);
  out.log = kerf::diff::read_log(out.log_file);
}

const Data& data() {
  static Data d;
  static const bool filled = (fill(d), true);
  (void)filled;
  return d;
}

void BM_Diff_Compute(benchmark::State& state) {
  const Data& d = data();
  const kerf::diff::PlanPath plan(d.plan, d.plan_file);
  for (auto _ : state) {
    const kerf::diff::DiffResult r = kerf::diff::diff(plan, d.log);
    benchmark::DoNotOptimize(r.overall.cross_track.rms);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kLogRows));
}

void BM_Diff_ReadAndCompute(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) {
    const kerf::formats::Trajectory traj = kerf::formats::read_trajectory(d.plan_file);
    const kerf::diff::PlanPath plan(traj, d.plan_file);
    const kerf::diff::Log log = kerf::diff::read_log(d.log_file);
    const kerf::diff::DiffResult r = kerf::diff::diff(plan, log);
    benchmark::DoNotOptimize(r.overall.cross_track.rms);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kLogRows));
}

}  // namespace

BENCHMARK(BM_Diff_Compute)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Diff_ReadAndCompute)->Unit(benchmark::kMillisecond)->Iterations(3);
