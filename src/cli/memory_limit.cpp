#include "cli/memory_limit.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>

namespace kerf::cli {
namespace {

// Leaves a quarter of the machine to everything else; planning big drawings needs well under
// a gigabyte (docs/formats.md, Limits), so 1 GiB is the floor on small machines.
constexpr double kShareOfPhysicalMemory = 0.75;
constexpr size_t kMinimumDefault = size_t{1} << 30;

}  // namespace

std::optional<size_t> parse_memory_size(const std::string& text) {
  if (text.empty()) return std::nullopt;
  size_t shift = 0;
  std::string digits = text;
  const char unit = static_cast<char>(std::toupper(static_cast<unsigned char>(text.back())));
  if (unit == 'K' || unit == 'M' || unit == 'G' || unit == 'T') {
    shift = unit == 'K' ? 10 : unit == 'M' ? 20 : unit == 'G' ? 30 : 40;
    digits.pop_back();
  }
  size_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty()) return std::nullopt;
  if (shift > 0 && value > (~size_t{0} >> shift)) return std::nullopt;
  return value << shift;
}

size_t default_memory_limit() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return kMinimumDefault;
  const double physical = static_cast<double>(pages) * static_cast<double>(page);
  return std::max(kMinimumDefault, static_cast<size_t>(kShareOfPhysicalMemory * physical));
}

bool apply_memory_limit(size_t bytes) {
  if (bytes == 0) return true;
  rlimit current{};
  if (::getrlimit(RLIMIT_AS, &current) != 0) return false;
  rlim_t soft = static_cast<rlim_t>(bytes);
  if (current.rlim_max != RLIM_INFINITY) soft = std::min(soft, current.rlim_max);
  if (current.rlim_cur != RLIM_INFINITY) soft = std::min(soft, current.rlim_cur);
  const rlimit wanted{soft, current.rlim_max};
  return ::setrlimit(RLIMIT_AS, &wanted) == 0;
}

std::string describe_bytes(size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GiB", static_cast<double>(bytes) / static_cast<double>(size_t{1} << 30));
  return buf;
}

}  // namespace kerf::cli
