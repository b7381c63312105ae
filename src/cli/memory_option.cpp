#include "cli/memory_option.hpp"

#include <iostream>

#include "cli/memory_limit.hpp"

namespace kerf::cli {

void add_memory_option(CLI::App& cmd, std::string& size) {
  cmd.add_option("--max-memory", size,
                 "Address-space limit: 4G, 512M, 0 for none (default: 3/4 of physical memory, " +
                     describe_bytes(default_memory_limit()) + " here)")
      ->check([](const std::string& text) {
        return parse_memory_size(text) ? std::string() : "'" + text + "' is not a size like 4G, 512M or 0";
      });
}

bool apply_memory_option(const std::string& size, const std::string& command) {
  const size_t bytes = size.empty() ? default_memory_limit() : parse_memory_size(size).value_or(0);
  if (apply_memory_limit(bytes)) return true;
  std::cerr << "kerf " << command << ": --max-memory: the system refused the limit\n";
  return false;
}

std::string out_of_memory(const std::string& file) {
  return file + ": out of memory: it needs more than --max-memory allows";
}

}  // namespace kerf::cli
