// The frame every `kerf` subcommand shares: its arguments made with it, the options all commands
// that read user files have (--max-memory; the reader options when the arguments hold a
// ReaderArgs `reader`), the callback that sets the exit status, and the one way an error is
// told ("kerf COMMAND: ..." on stderr, status 1).
//
// Use: auto [cmd, args] = make_command<InfoArgs>(app, "info", "Report ...");
//      add_input_files(*cmd, "files", args->files, ...);  (the command's own options)
//      finish_command(*cmd, args, status, run_info);
// and inside run_info, around each input: return run_reporting_errors("info", file, [&] { ... });
#pragma once

#include <iostream>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "cli/exit_status.hpp"
#include "cli/memory_option.hpp"
#include "cli/read_options.hpp"

namespace kerf::cli {

template <class Args>
struct Command {
  CLI::App* cmd;
  std::shared_ptr<Args> args;
};

template <class Args>
Command<Args> make_command(CLI::App& app, const std::string& name, const std::string& about) {
  return {app.add_subcommand(name, about), std::make_shared<Args>()};
}

// Adds the shared options after the command's own (so --help lists them last) and the callback
// that sets `status` to run(args).
template <class Args>
void finish_command(CLI::App& cmd, const std::shared_ptr<Args>& args, ExitStatus& status,
                    ExitStatus (*run)(const Args&)) {
  add_memory_option(cmd, args->max_memory);
  if constexpr (requires { args->reader; }) add_reader_options(cmd, args->reader);
  cmd.callback([args, &status, run] { status = run(*args); });
}

// A required positional argument naming existing files (or one file): a missing one is a usage
// error (status 2) before any work.
template <class Target>
CLI::Option* add_input_files(CLI::App& cmd, const std::string& name, Target& files, const std::string& about) {
  return cmd.add_option(name, files, about)->required()->check(CLI::ExistingFile);
}

// body()'s status; an exception it throws is one line on stderr and ExitStatus::Failed. An
// allocation failure names `reading`: the file being read, which body may change as it goes.
template <class Body>
ExitStatus run_reporting_errors(const std::string& command, const std::string& reading, Body&& body) {
  try {
    return std::forward<Body>(body)();
  } catch (const std::bad_alloc&) {
    std::cerr << "kerf " << command << ": " << out_of_memory(reading) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "kerf " << command << ": " << e.what() << "\n";
  }
  return ExitStatus::Failed;
}

}  // namespace kerf::cli
