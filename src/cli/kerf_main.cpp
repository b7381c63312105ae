// kerf: plans cuts for robots with a linear blade. Thin: every command lives in kerf_cli.
#include <iostream>

#include "cli/commands.hpp"


int main(int argc, char** argv) {
  CLI::App app{"kerf: cut planning for robots with a linear blade (jigsaw, band saw, scroll saw)",
               "kerf"};
  app.set_version_flag("--version", std::string("kerf ") + KERF_VERSION);
  app.require_subcommand(1);
  kerf::cli::ExitStatus status = kerf::cli::ExitStatus::Ok;
  kerf::cli::add_plan_command(app, status);
  kerf::cli::add_info_command(app, status);
  kerf::cli::add_check_command(app, status);
  kerf::cli::add_report_command(app, status);
  kerf::cli::add_diff_command(app, status);
  kerf::cli::add_view_command(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return code(rc == 0 ? kerf::cli::ExitStatus::Ok : kerf::cli::ExitStatus::Usage);
  }
  return code(status);
}
