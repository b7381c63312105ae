// `kerf diff PLAN.traj.csv RUN.csv [-o FILE.svg|.pdf|.png] [--json] [--max-error MM]`: how well
// a run followed its plan (docs/diff.md). Exit 0 figures computed; 1 bad input, or the peak
// cross-track error above --max-error; 2 usage.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/memory_option.hpp"
#include "diff/figures.hpp"
#include "diff/log.hpp"
#include "diff/match.hpp"
#include "diff/output.hpp"
#include "exporters/diff_plot.hpp"
#include "formats/digest.hpp"
#include "formats/trajectory.hpp"

namespace kerf::cli {
namespace {

struct DiffArgs {
  std::string plan;
  std::string log;
  std::string output;  // empty: no plot
  bool json = false;
  std::optional<double> max_error;
  double coverage_tolerance = diff::kCoverageToleranceMm;
  std::string max_memory;  // "" = the default (cli/memory_option.hpp)
};

// A run log names the program it ran: say so when it is not this plan.
void check_program(const DiffArgs& a, const diff::Log& log) {
  if (!log.program_sha256) return;
  std::string sha;
  try {
    sha = formats::sha256_of_file(a.plan);
  } catch (const formats::InputError&) {
    return;
  }
  if (sha != *log.program_sha256)
    std::cerr << "kerf diff: warning: " << a.log << " ran " << log.program_file.value_or("a program")
              << " (sha256 " << log.program_sha256->substr(0, 12) << "...), not " << a.plan << " (sha256 "
              << sha.substr(0, 12) << "...)\n";
}

// `reading` is set to the file an allocation failure would name: the plan, then the log.
ExitStatus run_diff(const DiffArgs& a, std::string& reading) {
  reading = a.plan;
  const formats::Trajectory trajectory = formats::read_trajectory(a.plan);
  const diff::PlanPath plan(trajectory, a.plan);
  reading = a.log;
  const diff::Log log = diff::read_log(a.log);
  for (const std::string& w : log.warnings) std::cerr << "kerf diff: warning: " << w << "\n";
  check_program(a, log);
  diff::DiffOptions options;
  options.coverage_tolerance_mm = a.coverage_tolerance;
  const diff::DiffResult result = diff::diff(plan, log, options);
  if (result.matches.empty()) {
    std::cerr << "kerf diff: " << a.log << ": no row with a pose: nothing to compare\n";
    return ExitStatus::Failed;
  }
  const diff::DiffSource source = diff::source_of(plan, a.plan, log);
  std::optional<diff::ErrorLimit> limit;
  if (a.max_error) limit = diff::ErrorLimit{*a.max_error, result.overall.cross_track.max > *a.max_error};
  if (!a.output.empty()) exporters::write_diff_plot(a.output, {plan, log, result, source});
  std::cout << (a.json ? diff::diff_json(source, result, limit) : diff::diff_text(source, result, limit));
  if (!a.output.empty() && !a.json) std::cout << "  plot -> " << a.output << "\n";
  return limit && limit->exceeded ? ExitStatus::Failed : ExitStatus::Ok;
}

// run_diff under --max-memory, its errors as one message each.
ExitStatus guarded_diff(const DiffArgs& a) {
  if (!apply_memory_option(a.max_memory, "diff")) return ExitStatus::Failed;
  std::string reading = a.plan;
  return run_reporting_errors("diff", reading, [&] { return run_diff(a, reading); });
}

}  // namespace

void add_diff_command(CLI::App& app, ExitStatus& status) {
  auto [cmd, args] = make_command<DiffArgs>(app, "diff", "Compare a run's log with its plan: error figures and plots");
  add_input_files(*cmd, "plan", args->plan, "The planned trajectory S.traj.csv");
  add_input_files(*cmd, "log", args->log, "A kerf-run log or a kerf-sim truth log (told apart by their headers)");
  cmd->add_option("-o,--output", args->output, "Write the plot: FILE.svg, FILE.pdf or FILE.png")
      ->check([](const std::string& path) {
        return exporters::diff_plot_format(path) ? std::string() : std::string("the plot is .svg, .pdf or .png");
      });
  cmd->add_flag("--json", args->json, "Print the figures as JSON (docs/formats.md)");
  cmd->add_option("--max-error", args->max_error, "Exit 1 when the peak cross-track error is above MM")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--coverage-tol", args->coverage_tolerance,
                  "Distance within which the run covers the plan, mm")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  finish_command(*cmd, args, status, guarded_diff);
}

}  // namespace kerf::cli
