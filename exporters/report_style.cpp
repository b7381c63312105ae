// The words and numbers the report prints (report_style.hpp).
#include "exporters/report_style.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kerf::exporters::detail {

const char* type_name(char t) {
  switch (t) {
    case 'O': return "Outside";
    case 'C': return "Convex";
    case 'I': return "Interior";
    case 'S': return "Saw-tooth";
    default: return "Link";
  }
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string length_text(double mm) {
  if (std::abs(mm) >= 1000.0) return fmt("%.3f m", mm / 1000.0);
  return fmt("%.1f mm", mm);
}

std::string duration_text(double s) {
  const long total = std::lround(std::max(0.0, s));
  char buf[64];
  if (total >= 3600)
    std::snprintf(buf, sizeof buf, "%ld h %02ld min %02ld s", total / 3600, (total / 60) % 60, total % 60);
  else if (total >= 60)
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", total / 60, total % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld s", total);
  return buf;
}

std::string basename_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace kerf::exporters::detail
