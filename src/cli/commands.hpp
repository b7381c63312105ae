// The `kerf` subcommands. Each adds itself to the app; its callback sets `status` to the
// process exit status (cli/exit_status.hpp).
// Internal to src/cli: no other library includes CLI11.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/exit_status.hpp"

namespace kerf::cli {

void add_info_command(CLI::App& app, ExitStatus& status);
void add_plan_command(CLI::App& app, ExitStatus& status);
void add_check_command(CLI::App& app, ExitStatus& status);
void add_report_command(CLI::App& app, ExitStatus& status);
void add_diff_command(CLI::App& app, ExitStatus& status);
void add_view_command(CLI::App& app, ExitStatus& status);

}  // namespace kerf::cli
