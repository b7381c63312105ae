// kerf_scale: one measurement per process, so that the peak memory (getrusage ru_maxrss) is
// that of the one drawing measured. Driven by tests/bench/scale.py (./scripts/bench --scale).
//   kerf_scale closure KIND N          waste map, curves and sections of every loop: what
//                                      decides what is in the closure
//   kerf_scale plan KIND N             the whole SectionPlanner::solve
// (build_outline, which cleans, checks and nests the loops, is timed apart: outline_seconds)
//   kerf_scale write svg|dxf|stl KIND N FILE
//   kerf_scale read FILE               formats::read_drawing, as kerf plan calls it
// Prints one JSON object. Times are the fastest of as many runs as fit in kMinSeconds (at
// least one), wall (steady clock) and CPU (getrusage, user + system); peak_mb is the process's peak resident set, input_mb the
// peak before the measured stage began (the generated drawing, libraries).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <string>

#include "tests/bench/shapes.hpp"
#include "cli/process_heap.hpp"
#include "formats/readers.hpp"
#include "geometry/outline.hpp"
#include "planner/curve.hpp"
#include "planner/section_planner.hpp"
#include "planner/sections.hpp"
#include "planner/waste_map.hpp"

namespace {

using kerf::bench::ShapeKind;

// Small inputs take milliseconds: repeat them for this long and keep the fastest run.
constexpr double kMinSeconds = 0.5;
constexpr int kMaxRuns = 20;

double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto sec = [](timeval t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

// Wall and CPU seconds of the fastest run: on a shared machine CPU time is the steadier one.
struct Timing {
  double wall = 1e300, cpu = 1e300;
};

Timing fastest(const std::function<void()>& run) {
  Timing best;
  double total = 0.0;
  for (int i = 0; i < kMaxRuns && (i == 0 || total < kMinSeconds); ++i) {
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    run();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best.wall = std::min(best.wall, s);
    best.cpu = std::min(best.cpu, cpu_seconds() - c0);
    total += s;
  }
  return best;
}

std::size_t vertices(const kerf::geometry::Outline& o) {
  std::size_t n = 0;
  for (const auto& l : o.loops) n += l.points.size();
  return n;
}

// The stage of SectionPlanner::solve before any path is planned.
std::size_t closure(const kerf::geometry::Outline& target, const kerf::planner::PlannerConfig& cfg) {
  const kerf::planner::WasteMap waste(target, cfg.waste_tol);
  std::size_t runs = 0;
  for (const auto& loop : target.loops) {
    const kerf::planner::Curve curve(loop.points, cfg.waste_tol, 0.5 * cfg.coverage_tol, cfg.corner_angle);
    runs += kerf::planner::make_sections(curve, waste, cfg, loop.is_hole()).runs.size();
  }
  return runs;
}

int shape_stage(const std::string& stage, ShapeKind kind, std::size_t n) {
  const double before = peak_mb();
  const auto loops = kerf::bench::make_loops(kind, n);
  kerf::geometry::Outline outline;
  const double outline_seconds = fastest([&] { outline = kerf::geometry::build_outline(loops, {}); }).wall;
  const double input = peak_mb();
  const kerf::planner::PlannerConfig cfg;
  std::size_t sections = 0;
  std::string status = "complete";
  Timing seconds;
  if (stage == "closure") {
    seconds = fastest([&] { sections = closure(outline, cfg); });
  } else {
    const kerf::planner::SectionPlanner planner(cfg);
    seconds = fastest([&] {
      const kerf::planner::Plan plan = planner.solve(outline);
      sections = plan.sections.size();
      status = plan.status == kerf::planner::PlanStatus::Complete ? "complete" : "incomplete";
    });
  }
  std::printf(
      "{\"stage\": \"%s\", \"kind\": \"%s\", \"vertices\": %zu, \"loops\": %zu, \"sections\": %zu, "
      "\"status\": \"%s\", \"seconds\": %.6f, \"cpu_seconds\": %.6f, \"outline_seconds\": %.6f, \"peak_mb\": %.1f, \"input_mb\": %.1f, \"start_mb\": %.1f}\n",
      stage.c_str(), std::string(kerf::bench::to_string(kind)).c_str(), vertices(outline),
      outline.loops.size(), sections, status.c_str(), seconds.wall, seconds.cpu, outline_seconds, peak_mb(), input, before);
  return 0;
}

int write(const std::string& format, ShapeKind kind, std::size_t n, const std::string& file) {
  const auto loops = kerf::bench::make_loops(kind, n);
  if (format == "svg") kerf::bench::write_svg(loops, file);
  else if (format == "dxf") kerf::bench::write_dxf(loops, file);
  else if (format == "stl") kerf::bench::write_stl(loops, file);
  else throw std::invalid_argument("unknown format " + format);
  return 0;
}

int read(const std::string& file) {
  kerf::cli::prepare_heap();  // as kerf plan and kerf info read: the reader's own cost, not glibc's defaults
  std::size_t loops = 0, points = 0;
  const Timing seconds = fastest([&] {
    const kerf::formats::Drawing d = kerf::formats::read_drawing(file, kerf::formats::ReadOptions{});
    loops = d.outline.loops.size();
    points = vertices(d.outline);
  });
  std::printf("{\"stage\": \"read\", \"file\": \"%s\", \"loops\": %zu, \"vertices\": %zu, "
              "\"seconds\": %.6f, \"cpu_seconds\": %.6f, \"peak_mb\": %.1f}\n",
              file.c_str(), loops, points, seconds.wall, seconds.cpu, peak_mb());
  return 0;
}

int usage() {
  std::fputs("usage: kerf_scale closure|plan KIND N | write svg|dxf|stl KIND N FILE | read FILE\n",
             stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if ((cmd == "closure" || cmd == "plan") && argc == 4)
      return shape_stage(cmd, kerf::bench::shape_kind(argv[2]), std::stoul(argv[3]));
    if (cmd == "write" && argc == 6)
      return write(argv[2], kerf::bench::shape_kind(argv[3]), std::stoul(argv[4]), argv[5]);
    if (cmd == "read" && argc == 3) return read(argv[2]);
    return usage();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kerf_scale: %s\n", e.what());
    return 1;
  }
}
