#include "formats/size_limit.hpp"

#include <cstdio>
#include <filesystem>

#include "formats/input_error.hpp"

namespace kerf::formats {
namespace {

std::string size_text(std::uintmax_t bytes) {
  char buf[32];
  if (bytes >= (std::uintmax_t{1} << 30))
    std::snprintf(buf, sizeof buf, "%.1f GiB", static_cast<double>(bytes) / static_cast<double>(1 << 30));
  else
    std::snprintf(buf, sizeof buf, "%.0f MiB", static_cast<double>(bytes) / static_cast<double>(1 << 20));
  return buf;
}

}  // namespace

void refuse_larger_than(const std::string& path, std::uintmax_t limit, const std::string& what) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size <= limit) return;
  throw InputError(path, "", "the file is " + size_text(size) + ", over the " + size_text(limit) +
                                 " limit for " + what);
}

}  // namespace kerf::formats
