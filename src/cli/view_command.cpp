// `kerf view S.plan.json [--run RUN.csv] [-o S.html]`: one self-contained HTML page to pan,
// zoom, hover and play a plan, and to overlay a logged run (docs/report.md, "Viewer").
#include <iostream>
#include <optional>
#include <string>

#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/memory_option.hpp"
#include "exporters/plan_json_read.hpp"
#include "view/view.hpp"

namespace kerf::cli {
namespace {

struct ViewArgs {
  std::string plan;
  std::string run;     // empty: no run overlay
  std::string output;  // empty: S.html beside the plan
  std::string max_memory;  // "" = the default (cli/memory_option.hpp)
};

ExitStatus run_view(const ViewArgs& args) {
  if (!apply_memory_option(args.max_memory, "view")) return ExitStatus::Failed;
  return run_reporting_errors("view", args.plan, [&] {
    const std::optional<std::string> run = args.run.empty() ? std::nullopt : std::optional<std::string>(args.run);
    const view::ViewInput in = view::read_view_input(args.plan, run);
    const std::string out = args.output.empty() ? exporters::plan_file_beside(args.plan, ".html") : args.output;
    view::write_view(in, out);
    std::cout << args.plan << (run ? " + " + *run : std::string()) << " -> " << out << " (" << in.rows.size()
              << " of " << in.trajectory_rows << " trajectory rows drawn)\n";
    for (const std::string& w : in.warnings) std::cout << "  warning: " << w << "\n";
    return ExitStatus::Ok;
  });
}

}  // namespace

void add_view_command(CLI::App& app, ExitStatus& status) {
  auto [cmd, args] =
      make_command<ViewArgs>(app, "view", "Write an interactive HTML viewer of a plan (and of a logged run)");
  add_input_files(*cmd, "plan", args->plan, "Plan summary S.plan.json (S.traj.csv is read from beside it)");
  cmd->add_option("--run", args->run, "A kerf-run log or a kerf-sim truth log to overlay")->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "The HTML file (default: S.html beside the plan)");
  finish_command(*cmd, args, status, run_view);
}

}  // namespace kerf::cli
