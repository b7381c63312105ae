// `--max-memory SIZE`, the one definition shared by every kerf command that reads user files
// (info, plan, check, report, view, diff): the option, applying it before any work, and the one
// message for an allocation it refused. kerf-run and kerf-sim read no drawings and have none.
//
// Use: add_memory_option(cmd, args.max_memory) when the command is made; in its callback,
// apply_memory_option(args.max_memory, "info") first; catch std::bad_alloc around each input
// and print "kerf info: " + out_of_memory(file).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace kerf::cli {

// The option, checked as it is parsed (a malformed size is a usage error, status 2).
// `size` stays "" for the default, default_memory_limit().
void add_memory_option(CLI::App& cmd, std::string& size);

// Lowers the address-space limit to `size`. False, after printing
// "kerf COMMAND: --max-memory: the system refused the limit", when the kernel refused.
bool apply_memory_option(const std::string& size, const std::string& command);

// "FILE: out of memory: it needs more than --max-memory allows".
std::string out_of_memory(const std::string& file);

}  // namespace kerf::cli
