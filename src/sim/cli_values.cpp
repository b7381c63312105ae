#include "sim/cli_values.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

namespace kerf::sim {

Pose parse_start(const std::string& text) {
  std::array<double, 3> v{};
  std::string_view rest(text);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t comma = i + 1 < v.size() ? rest.find(',') : rest.size();
    const std::string_view field = rest.substr(0, comma);
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, v[i]);
    if (comma == std::string_view::npos || field.empty() || ec != std::errc() || ptr != end ||
        !std::isfinite(v[i]))
      throw UsageError("--start '" + text + "': expected X,Y,THETA (mm, mm, rad), three numbers");
    rest = comma < rest.size() ? rest.substr(comma + 1) : std::string_view();
  }
  return Pose{v[0], v[1], v[2]};
}

}  // namespace kerf::sim
