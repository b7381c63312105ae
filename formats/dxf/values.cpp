#include "formats/dxf/values.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <sstream>

namespace kerf::formats::dxf {
namespace {

// Characters of a value quoted in a message, then "...": a damaged file's line of garbage
// stays a short message (tests/formats/dxf_reader_test.cpp, DxfBadInput.GeneratedFiles).
constexpr size_t kMaxQuoted = 40;

}  // namespace

ValueKind kind_of(int code) {
  if ((code >= 10 && code <= 59) || (code >= 110 && code <= 149) || (code >= 210 && code <= 239) ||
      (code >= 460 && code <= 469) || (code >= 1010 && code <= 1059))
    return ValueKind::Float;
  if ((code >= 60 && code <= 99) || (code >= 160 && code <= 179) || (code >= 270 && code <= 299) ||
      (code >= 370 && code <= 389) || (code >= 400 && code <= 409) || (code >= 420 && code <= 429) ||
      (code >= 440 && code <= 459) || (code >= 1060 && code <= 1071))
    return ValueKind::Int;
  return ValueKind::Text;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::optional<double> parse_float(std::string_view v) {
  const std::string_view t = trim(v);
  if (t.find(',') != std::string_view::npos) {  // a decimal comma: parsed from a copy with '.'
    std::string s(t);
    std::replace(s.begin(), s.end(), ',', '.');
    return parse_float(s);
  }
  const char* b = t.data();
  const char* e = b + t.size();
  if (b != e && *b == '+') ++b;
  double x = 0;
  const auto r = std::from_chars(b, e, x, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != e || b == e) return std::nullopt;
  return x;
}

std::optional<long long> parse_int(std::string_view v) {
  const std::string_view s = trim(v);
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  long long x = 0;
  const auto r = std::from_chars(b, e, x);
  if (r.ec != std::errc() || r.ptr != e || b == e) return std::nullopt;
  return x;
}

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::toupper(c); });
  return u;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

std::string quote(std::string_view v) {
  std::string s = "'";
  for (size_t i = 0; i < v.size() && i < kMaxQuoted; ++i) {
    const unsigned char c = static_cast<unsigned char>(v[i]);
    s += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (v.size() > kMaxQuoted) s += "...";
  return s + "'";
}

}  // namespace kerf::formats::dxf
