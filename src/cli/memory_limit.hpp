// What `--max-memory SIZE` (cli/memory_option.hpp, every command that reads user files) does:
// caps the process's address space (setrlimit RLIMIT_AS), so an input that slips past the
// readers' count limits (docs/formats.md, Limits) ends in std::bad_alloc, reported as one
// error, instead of exhausting the machine.
//
// Use: parse_memory_size() on the option's text, then apply_memory_limit() once, before any
// work starts. It does NOT count memory itself: the kernel does, in address space (which is
// more than resident memory: thread stacks and malloc arenas count in full).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace kerf::cli {

// "4G", "512M", "2048K", "1073741824" (bytes), or "0" (no limit); nullopt if malformed.
std::optional<size_t> parse_memory_size(const std::string& text);

// The default: three quarters of the machine's physical memory, at least 1 GiB.
size_t default_memory_limit();

// Lowers RLIMIT_AS to `bytes` (0: leaves it). Returns false if the kernel refused.
bool apply_memory_limit(size_t bytes);

// "3.0 GiB", for messages.
std::string describe_bytes(size_t bytes);

}  // namespace kerf::cli
