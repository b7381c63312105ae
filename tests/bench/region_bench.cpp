// The filled region of k copies of one part drawn on top of one another (a CAD drawing that
// repeats its entities; parts nested with shared edges): k rectangles 100 x 50 mm sharing three
// edges, each with its own top edge 1 um higher than the last. CGAL's sweep merged the
// overlapping edges at a cost cubic in k (0.55 s at k = 200, 4.5 s at 400); they are merged
// before it now (geometry/cgal/overlaps.hpp): 6, 24 and 120 ms at k = 100, 200 and 400, most
// of it find_contacts listing every pair of copies that meet (k (k - 1) / 2 of them).
#include <benchmark/benchmark.h>

#include "geometry/region.hpp"

namespace {

void BM_RegionOfOverlappingCopies(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  std::vector<kerf::geometry::SourceLoop> loops;
  for (int i = 0; i < k; ++i) {
    const double top = 50.0 + 0.001 * i;
    loops.push_back({{{0, 0}, {100, 0}, {100, top}, {0, 50}}, "copy " + std::to_string(i)});
  }
  for (auto _ : state) {
    auto r = kerf::geometry::resolve_loops(loops, kerf::geometry::LoopMode::Region, {});
    benchmark::DoNotOptimize(r);
  }
  state.counters["copies"] = k;
}
BENCHMARK(BM_RegionOfOverlappingCopies)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);

}  // namespace
