// The `kerf` subcommands. Each adds itself to the app; its callback sets `status` to the
// process exit status (0 ok, 1 bad input or failed check, 2 usage, 3 planned but incomplete).
// Internal to src/cli: no other library includes CLI11.
#pragma once

#include <CLI/CLI.hpp>

namespace kerf::cli {

void add_info_command(CLI::App& app, int& status);
void add_plan_command(CLI::App& app, int& status);
void add_check_command(CLI::App& app, int& status);
void add_report_command(CLI::App& app, int& status);
void add_diff_command(CLI::App& app, int& status);
void add_view_command(CLI::App& app, int& status);

}  // namespace kerf::cli
