// End-to-end planning time of a smooth outline drawn with 10^3 to 10^5 vertices (the
// target: 10^5 vertices in under 1 s on a 2-core machine). Medians over repetitions.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "geometry/outline.hpp"
#include "planner/section_planner.hpp"

namespace {

// A 500 mm blob with a gentle bay: mostly O, a little I, drawn with n vertices.
kerf::geometry::Outline blob(int n) {
  kerf::geometry::Polyline ring;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    const double r = 500 * (1 + 0.12 * std::cos(3 * t) + 0.05 * std::sin(5 * t));
    ring.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return kerf::geometry::build_outline({{ring, "blob"}}, {});
}

void BM_PlanSmoothOutline(benchmark::State& state) {
  const kerf::geometry::Outline outline = blob(static_cast<int>(state.range(0)));
  const kerf::planner::SectionPlanner planner(kerf::planner::PlannerConfig{});
  for (auto _ : state) {
    kerf::planner::Plan plan = planner.solve(outline);
    benchmark::DoNotOptimize(plan);
  }
  state.counters["vertices"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_PlanSmoothOutline)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// The paper's cardioid (a = 300 mm, Rmin 127 mm), drawn with n vertices: the cusp's S run,
// with its branches and passes, is where the planner spends its time.
void BM_PlanCardioid(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  kerf::geometry::Polyline ring;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n, a = 300.0;
    ring.push_back({a * (2 * std::cos(t) - std::cos(2 * t)), a * (2 * std::sin(t) - std::sin(2 * t))});
  }
  const kerf::geometry::Outline outline = kerf::geometry::build_outline({{ring, "cardioid"}}, {});
  const kerf::planner::SectionPlanner planner(kerf::planner::PlannerConfig{});
  double travel = 0.0;
  for (auto _ : state) {
    kerf::planner::Plan plan = planner.solve(outline);
    travel = plan.total_length();
    benchmark::DoNotOptimize(plan);
  }
  state.counters["travel_mm"] = travel;
}
BENCHMARK(BM_PlanCardioid)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);

void BM_BuildOutline(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  kerf::geometry::Polyline ring;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    ring.push_back({500 * std::cos(t), 500 * std::sin(t)});
  }
  for (auto _ : state) {
    auto o = kerf::geometry::build_outline({{ring, "circle"}}, {});
    benchmark::DoNotOptimize(o);
  }
}
BENCHMARK(BM_BuildOutline)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
