#include "tests/fuzz/child_coverage.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

// The linker's bounds of the section of inline 8-bit counters (-fsanitize=fuzzer puts every
// instrumented file's counters there); weak, so a build without them still links.
extern "C" {
extern uint8_t __start___sancov_cntrs[] __attribute__((weak, visibility("hidden")));
extern uint8_t __stop___sancov_cntrs[] __attribute__((weak, visibility("hidden")));
}

namespace kerf::fuzz {
namespace {

size_t counters_size() {
  return __start___sancov_cntrs == nullptr ? 0 : static_cast<size_t>(__stop___sancov_cntrs - __start___sancov_cntrs);
}

}  // namespace

std::string counters_snapshot() {
  return std::string(reinterpret_cast<const char*>(__start___sancov_cntrs), counters_size());
}

void reset_counters() { std::fill(__start___sancov_cntrs, __start___sancov_cntrs + counters_size(), uint8_t{0}); }

std::string take_counters(const std::string& bytes) {
  const size_t n = counters_size();
  if (bytes.size() < n) return {};
  for (size_t i = 0; i < n; ++i)
    __start___sancov_cntrs[i] = std::max(__start___sancov_cntrs[i], static_cast<uint8_t>(bytes[i]));
  return bytes.substr(n);
}

}  // namespace kerf::fuzz
