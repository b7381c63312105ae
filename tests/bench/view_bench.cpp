// kerf view on a 10^5-row trajectory: the time to decimate and write the page, and its size
// (counter "page_MB", which the issue bounds at 5 MB). The time to be interactive in the
// browser is measured by tests/view/browser_test.py --bench; with KERF_VIEW_BENCH_PAGE=FILE
// set, this benchmark also writes its page there, for `browser_test.py --bench --page FILE`.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>

#include "view/view.hpp"

namespace {

constexpr int kRows = 100000;  // the size
constexpr double kDt = 0.05;   // s, the planner's default row interval

// A plan of one loop (a rounded rectangle, 8 sections) and a trajectory that goes round it
// several times at a varying speed, with a dwell and a reversal every few hundred rows.
kerf::view::ViewInput synthetic_input() {
  kerf::view::ViewPlan plan;
  plan.file.source_file = "synthetic";
  plan.file.rmin = 127.0;
  plan.file.has_geometry = true;
  kerf::exporters::PlanFileLoop loop;
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * M_PI * i / 400;
    loop.points.push_back({600 * std::cos(a) + 0.0, 300 * std::sin(a)});
  }
  plan.file.loops.push_back(loop);
  for (int k = 0; k < 8; ++k) {
    kerf::view::ViewSection s;
    s.id = k, s.loop = 0, s.order = k, s.direction = 1;
    s.type = k % 2 ? 'C' : 'O';
    s.s0 = 350.0 * k, s.s1 = 350.0 * (k + 1), s.length = 350.0;
    s.points = kerf::view::loop_stretch(loop.points, s.s0, s.s1, s.length);
    plan.sections.push_back(s);
  }
  kerf::formats::Trajectory traj;
  double s = 0.0;
  for (int i = 0; i < kRows; ++i) {
    const int phase = i % 600;
    const int dir = phase < 500 ? 1 : phase < 520 ? 0 : -1;
    const double v = dir * (10.0 + 15.0 * std::sin(i * 0.01) * std::sin(i * 0.01));
    kerf::formats::TrajectoryRow r;
    const double a = s / 450.0;
    r.t = i * kDt, r.x = 600 * std::cos(a), r.y = 300 * std::sin(a), r.theta = a + M_PI / 2, r.v = v;
    r.dir = dir, r.section = static_cast<int>(std::fmod(s / 350.0, 8.0)), r.kind = r.section % 2 ? 'C' : 'O';
    traj.rows.push_back(r);
    s += v * kDt;
  }
  return kerf::view::make_view_input(plan, traj, std::nullopt);
}

void BM_ViewPage100k(benchmark::State& state) {
  const kerf::view::ViewInput probe = synthetic_input();
  size_t bytes = 0;
  for (auto _ : state) {
    const kerf::view::ViewInput in = synthetic_input();
    const std::string html = kerf::view::render_view(in);
    bytes = html.size();
    benchmark::DoNotOptimize(html.data());
  }
  if (const char* page = std::getenv("KERF_VIEW_BENCH_PAGE")) kerf::view::write_view(probe, page);
  state.counters["page_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["rows_kept"] = static_cast<double>(probe.rows.size());
}
BENCHMARK(BM_ViewPage100k)->Unit(benchmark::kMillisecond);

}  // namespace
