// kerf_run_figures PLAN.traj.csv RUN.truth.csv [CX CY R]: how far the simulated robot's true
// blade point strayed from the plan (peak and RMS, mm), and with a circle's centre and
// radius its radial error. A measuring tool for docs/executor.md, not a test.
#include <cstdio>
#include <cstdlib>

#include "formats/trajectory.hpp"
#include "tests/executor/truth_figures.hpp"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 6) {
    std::fprintf(stderr, "usage: kerf_run_figures PLAN.traj.csv RUN.truth.csv [CX CY R]\n");
    return 2;
  }
  const auto plan = kerf::formats::read_trajectory(argv[1]);
  const auto truth = kerf::test::read_truth(argv[2]);
  const auto f = kerf::test::truth_vs_plan(plan.rows, truth);
  std::printf("cross_track_peak_mm %.3f\ncross_track_rms_mm %.3f\nsamples %zu\npeak_at t %.2f s, (%.1f, %.1f) mm\n", f.peak,
              f.rms, f.samples, f.peak_t, f.peak_x, f.peak_y);
  if (argc == 6) {
    // Rows within 10 mm of the circle: the circle itself, not the way onto it.
    constexpr double kBand = 10.0;
    const auto c = kerf::test::truth_vs_circle(truth, std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]), kBand);
    std::printf("radial_peak_mm %.3f\nradial_rms_mm %.3f\nradial_samples %zu\n", c.peak, c.rms, c.samples);
  }
  return 0;
}
