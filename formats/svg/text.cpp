#include "formats/svg/text.hpp"

#include <algorithm>
#include <cctype>
#include <locale>
#include <sstream>

namespace kerf::formats::svg {

std::string fmt(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(6);
  s << v;
  return s.str();
}

// Appended piece by piece: GCC 12 at -O3 warns falsely (-Wrestrict) on "(" + std::string.
std::string fmt(geometry::Point p) {
  std::string s = "(";
  s += fmt(p.x);
  s += ", ";
  s += fmt(p.y);
  s += ")";
  return s;
}

std::string trim(std::string s) {
  const char* ws = " \t\r\n\f\v";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string clip(const std::string& s, size_t n) {
  return s.size() <= n ? s : s.substr(0, n) + "...";
}

}  // namespace kerf::formats::svg
