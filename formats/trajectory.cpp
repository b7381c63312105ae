#include "formats/trajectory.hpp"


#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string_view>

#include "formats/read_file.hpp"

namespace kerf::formats {
namespace {

constexpr std::string_view kMagic = "# kerf-trajectory 1";
constexpr std::string_view kMagicPrefix = "# kerf-trajectory ";
constexpr const char* kColumns[] = {"t", "x", "y", "theta", "v", "kappa", "dir", "cut", "section", "kind"};
constexpr size_t kColumnCount = sizeof(kColumns) / sizeof(kColumns[0]);
// Keys with typed fields; extra_json may not repeat them.
constexpr const char* kTypedKeys[] = {"units", "rmin", "feed", "dt", "kerf", "kerf_version", "source",
                                      "accel", "wheel_base", "wheel_max", "tool", "robot",
                                      "source_sha256"};

bool is_typed_key(const std::string& k) {
  for (const char* t : kTypedKeys)
    if (k == t) return true;
  return false;
}

std::string line_at(size_t n) { return "line " + std::to_string(n); }

std::string shown(std::string_view s) {
  constexpr size_t kMax = 40;
  std::string out(s.substr(0, kMax));
  if (s.size() > kMax) out += "...";
  return "'" + out + "'";
}

// ---- reading ----

class MetaParser {
 public:
  MetaParser(const std::string& path, const nlohmann::json& j) : path_(path), j_(j) {}

  [[noreturn]] void fail(const std::string& reason) const { throw InputError(path_, line_at(2), "metadata: " + reason); }

  double number(const char* key, bool positive, bool required = true, bool* present = nullptr) const {
    const auto it = j_.find(key);
    if (it == j_.end()) {
      if (required) fail(std::string("'") + key + "' is missing");
      if (present) *present = false;
      return 0.0;
    }
    if (present) *present = true;
    if (!it->is_number()) fail(std::string("'") + key + "' must be a number");
    const double v = it->get<double>();
    if (!std::isfinite(v) || (positive ? v <= 0.0 : v < 0.0))
      fail(std::string("'") + key + "' must be " + (positive ? "positive" : "zero or more") + ", not " + it->dump());
    return v;
  }
  std::optional<double> optional_number(const char* key) const {
    bool present = false;
    const double v = number(key, true, false, &present);
    return present ? std::optional<double>(v) : std::nullopt;
  }
  std::optional<std::string> string(const char* key, bool required) const {
    const auto it = j_.find(key);
    if (it == j_.end()) {
      if (required) fail(std::string("'") + key + "' is missing");
      return std::nullopt;
    }
    if (!it->is_string()) fail(std::string("'") + key + "' must be a string");
    return it->get<std::string>();
  }

 private:
  const std::string& path_;
  const nlohmann::json& j_;
};

TrajectoryMeta parse_meta(const std::string& path, std::string_view line) {
  if (line.substr(0, 2) != "# ")
    throw InputError(path, line_at(2), "expected '# ' followed by the JSON metadata object");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line.substr(2));
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
    throw InputError(path, line_at(2), std::string("metadata is not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(path, line_at(2), "metadata must be a JSON object");
  const MetaParser p(path, j);
  const std::string units = *p.string("units", true);
  if (units != "mm,s,rad") p.fail("'units' must be \"mm,s,rad\", not \"" + units + "\"");
  TrajectoryMeta m;
  m.rmin = p.number("rmin", true);
  m.feed = p.number("feed", true);
  m.dt = p.number("dt", true);
  m.kerf = p.number("kerf", false);
  m.source = *p.string("source", true);
  m.kerf_version = *p.string("kerf_version", true);
  m.accel = p.optional_number("accel");
  m.wheel_base = p.optional_number("wheel_base");
  m.wheel_max = p.optional_number("wheel_max");
  m.tool = p.string("tool", false);
  m.robot = p.string("robot", false);
  m.source_sha256 = p.string("source_sha256", false);
  nlohmann::json extra = nlohmann::json::object();
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!is_typed_key(it.key())) extra[it.key()] = it.value();
  if (!extra.empty()) m.extra_json = extra.dump();
  return m;
}

class RowParser {
 public:
  RowParser(const std::string& path, size_t line) : path_(path), line_(line) {}

  [[noreturn]] void fail(size_t col, std::string_view field, const std::string& what) const {
    throw InputError(path_, line_at(line_),
                     std::string("column '") + kColumns[col] + "': " + shown(field) + " " + what);
  }
  double real(size_t col, std::string_view f) const {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || ec != std::errc() || end != f.data() + f.size()) fail(col, f, "is not a number");
    if (!std::isfinite(v)) fail(col, f, "is not a finite number");
    return v;
  }
  int integer(size_t col, std::string_view f) const {
    int v = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || ec != std::errc() || end != f.data() + f.size()) fail(col, f, "is not an integer");
    return v;
  }

 private:
  const std::string& path_;
  size_t line_;
};

TrajectoryRow parse_row(const std::string& path, size_t line_no, std::string_view line) {
  std::string_view f[kColumnCount];
  size_t n = 0, start = 0;
  for (size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      if (n == kColumnCount)
        throw InputError(path, line_at(line_no), "more than " + std::to_string(kColumnCount) + " fields");
      f[n++] = line.substr(start, i - start);
      start = i + 1;
    }
  }
  if (n != kColumnCount)
    throw InputError(path, line_at(line_no),
                     std::to_string(n) + " field" + (n == 1 ? "" : "s") + ", expected " + std::to_string(kColumnCount));
  const RowParser p(path, line_no);
  TrajectoryRow r;
  r.t = p.real(0, f[0]);
  r.x = p.real(1, f[1]);
  r.y = p.real(2, f[2]);
  r.theta = p.real(3, f[3]);
  r.v = p.real(4, f[4]);
  r.kappa = p.real(5, f[5]);
  r.dir = p.integer(6, f[6]);
  if (r.dir < -1 || r.dir > 1) p.fail(6, f[6], "must be -1, 0 or 1");
  r.cut = p.integer(7, f[7]);
  if (r.cut < 0) p.fail(7, f[7], "must be 0 or more");
  r.section = p.integer(8, f[8]);
  if (r.section < -1) p.fail(8, f[8], "must be -1 or more");
  if (f[9].size() != 1 || std::string_view("OCISL").find(f[9][0]) == std::string_view::npos)
    p.fail(9, f[9], "must be one of O C I S L");
  r.kind = f[9][0];
  return r;
}

std::string read_whole_file(const std::string& path) {
  return read_file_bytes(path, {"is a directory, not a trajectory file", "cannot open: ", "read error"});
}

// ---- writing ----

// 10^d for the decimals the columns use, exact as doubles and as integers.
constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12};
constexpr int kMaxFastDecimals = 12;
// Scaled values below this magnitude have a spacing of at most 2^-12 (ulp of 2^40), so that
// a rounding of the product v * 10^d (half an ulp) is far below kTieMargin.
constexpr double kFastLimit = 1099511627776.0;  // 2^40
// A scaled value whose fraction is nearer a half than this goes the general way: there the
// product's own rounding might decide which way the exact value rounds.
constexpr double kTieMargin = 1e-3;

// std::to_chars(fixed, decimals) of v, when that is plain, into buf; returns the end, or
// nullptr for the general path. to_chars rounds the exact binary value to nearest; the
// product y = v * 10^d is within half an ulp of the exact scaled value, so whenever y's
// fraction keeps kTieMargin from one half the nearest integer to y is the nearest integer to
// the exact value. TrajectoryWriter.FastDecimalsAreToCharsDecimals (tests/timing) pins it.
template <int kDecimals>
char* fixed_fast(char* buf, double v) {
  static_assert(kDecimals > 0 && kDecimals <= kMaxFastDecimals);
  constexpr double kScale = kPow10[kDecimals];
  const double y = std::abs(v) * kScale;
  if (!(y < kFastLimit)) return nullptr;  // also NaN
  const double whole = std::floor(y), frac = y - whole;
  if (std::abs(frac - 0.5) < kTieMargin) return nullptr;
  const auto n = static_cast<uint64_t>(whole) + (frac > 0.5 ? 1u : 0u);
  constexpr auto kIntScale = static_cast<uint64_t>(kScale);
  char* p = buf;
  if (v < 0 && n != 0) *p++ = '-';  // a value that rounds to zero is written unsigned
  p = std::to_chars(p, p + 24, n / kIntScale).ptr;
  *p++ = '.';
  // The fraction's digits, zeros in front.
  char digits[24];
  const char* end = std::to_chars(digits, digits + sizeof digits, n % kIntScale).ptr;
  const auto len = static_cast<size_t>(end - digits);
  std::memset(p, '0', kDecimals - len);
  std::memcpy(p + (kDecimals - len), digits, len);
  return p + kDecimals;
}

char* fixed_fast(char* buf, double v, int decimals) {
  switch (decimals) {  // the columns' decimals (kFixedColumns); others go the general way
    case 6: return fixed_fast<6>(buf, v);
    case 9: return fixed_fast<9>(buf, v);
    case 10: return fixed_fast<10>(buf, v);
    default: return nullptr;
  }
}

// v with `decimals` digits after the point at p (room for 64 characters); returns the end.
char* put_fixed(char* p, double v, int decimals) {
  if (char* end = fixed_fast(p, v, decimals)) return end;
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (ec != std::errc()) throw std::invalid_argument("value too large to write: " + std::to_string(v));
  std::string_view s(buf, static_cast<size_t>(end - buf));
  // "-0.000000" reads back as zero but looks like a sign; write "0.000000".
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string_view::npos) s.remove_prefix(1);
  std::memcpy(p, s.data(), s.size());
  return p + s.size();
}

void require_finite(double v, const char* what, size_t row) {
  if (!std::isfinite(v))
    throw std::invalid_argument("trajectory row " + std::to_string(row) + ": " + what + " is not finite");
}

std::string meta_json(const TrajectoryMeta& m) {
  auto positive = [](double v, const char* key, bool allow_zero) {
    if (!std::isfinite(v) || (allow_zero ? v < 0 : v <= 0))
      throw std::invalid_argument(std::string("trajectory metadata: '") + key + "' must be " +
                                  (allow_zero ? "zero or more" : "positive"));
  };
  positive(m.rmin, "rmin", false);
  positive(m.feed, "feed", false);
  positive(m.dt, "dt", false);
  positive(m.kerf, "kerf", true);
  nlohmann::ordered_json j;
  j["units"] = "mm,s,rad";
  j["rmin"] = m.rmin;
  j["feed"] = m.feed;
  j["dt"] = m.dt;
  j["kerf"] = m.kerf;
  j["source"] = m.source;
  j["kerf_version"] = m.kerf_version;
  if (m.accel) {
    positive(*m.accel, "accel", false);
    j["accel"] = *m.accel;
  }
  if (m.wheel_base) {
    positive(*m.wheel_base, "wheel_base", false);
    j["wheel_base"] = *m.wheel_base;
  }
  if (m.wheel_max) {
    positive(*m.wheel_max, "wheel_max", false);
    j["wheel_max"] = *m.wheel_max;
  }
  if (m.tool) j["tool"] = *m.tool;
  if (m.robot) j["robot"] = *m.robot;
  if (m.source_sha256) j["source_sha256"] = *m.source_sha256;
  if (!m.extra_json.empty()) {
    nlohmann::ordered_json extra;
    try {
      extra = nlohmann::ordered_json::parse(m.extra_json);
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(std::string("trajectory metadata: extra_json is not valid JSON: ") + e.what());
    }
    if (!extra.is_object()) throw std::invalid_argument("trajectory metadata: extra_json must be a JSON object");
    for (auto it = extra.begin(); it != extra.end(); ++it) {
      if (is_typed_key(it.key()))
        throw std::invalid_argument("trajectory metadata: extra_json repeats the typed key '" + it.key() + "'");
      j[it.key()] = it.value();
    }
  }
  // One line by construction: dump() without indent escapes control characters in strings.
  return j.dump();
}

// The leading number columns, each with the decimals it is written with.
struct FixedColumn {
  double TrajectoryRow::*field;
  const char* name;
  int decimals;
};
constexpr FixedColumn kFixedColumns[] = {{&TrajectoryRow::t, "t", 6},     {&TrajectoryRow::x, "x", 6},
                                         {&TrajectoryRow::y, "y", 6},     {&TrajectoryRow::theta, "theta", 9},
                                         {&TrajectoryRow::v, "v", 6},     {&TrajectoryRow::kappa, "kappa", 10}};
constexpr size_t kFixedColumnCount = std::size(kFixedColumns);

// The magic line, the metadata line (validated here) and the column header.
std::string header(const Trajectory& tr) {
  std::string out;
  out.append(kMagic).append("\n# ").append(meta_json(tr.meta)).append("\n");
  out.append(kTrajectoryHeader).append("\n");
  return out;
}

void check_row(const TrajectoryRow& r, size_t i) {
  for (const FixedColumn& c : kFixedColumns) require_finite(r.*c.field, c.name, i);
  if (r.dir < -1 || r.dir > 1)
    throw std::invalid_argument("trajectory row " + std::to_string(i) + ": dir must be -1, 0 or 1");
  if (r.cut < 0) throw std::invalid_argument("trajectory row " + std::to_string(i) + ": cut must be 0 or more");
  if (r.section < -1)
    throw std::invalid_argument("trajectory row " + std::to_string(i) + ": section must be -1 or more");
  if (r.kind == '\0' || std::string_view("OCISL").find(r.kind) == std::string_view::npos)
    throw std::invalid_argument("trajectory row " + std::to_string(i) + ": kind must be one of O C I S L");
}

// One row, made in a buffer of its own and appended whole.
void append_row(std::string& out, const TrajectoryRow& r) {
  char row[kFixedColumnCount * 64 + 3 * 12 + 4];
  char* p = row;
  for (const FixedColumn& c : kFixedColumns) {
    p = put_fixed(p, r.*c.field, c.decimals);
    *p++ = ',';
  }
  for (int TrajectoryRow::*field : {&TrajectoryRow::dir, &TrajectoryRow::cut, &TrajectoryRow::section}) {
    p = std::to_chars(p, p + 12, r.*field).ptr;
    *p++ = ',';
  }
  *p++ = r.kind;
  *p++ = '\n';
  out.append(row, static_cast<size_t>(p - row));
}

// Rows are written in pieces of about this many bytes: the file (41 MB at 10^5 vertices) is
// never whole in memory, and a piece is large enough that the writes cost nothing extra.
constexpr size_t kWritePiece = size_t{1} << 20;

}  // namespace

Trajectory read_trajectory(const std::string& path) {
  const std::string text = read_whole_file(path);
  Trajectory tr;
  size_t pos = 0, line_no = 0;
  bool header_seen = false;
  // Yields the next line without its newline (and a trailing CR); false at the end.
  auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    line = std::string_view(text).substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    return true;
  };
  std::string_view line;
  if (!next_line(line)) throw InputError(path, line_at(1), "the file is empty");
  if (line != kMagic) {
    if (line.substr(0, kMagicPrefix.size()) == kMagicPrefix)
      throw InputError(path, line_at(1),
                       "unsupported trajectory version " + shown(line.substr(kMagicPrefix.size())) +
                           " (this kerf reads version 1)");
    throw InputError(path, line_at(1), "not a kerf trajectory: the first line must be '" + std::string(kMagic) + "'");
  }
  if (!next_line(line)) throw InputError(path, line_at(2), "missing the metadata line");
  tr.meta = parse_meta(path, line);
  while (next_line(line)) {
    if (!header_seen) {
      if (!line.empty() && line.front() == '#') continue;  // further comments are allowed
      if (line != kTrajectoryHeader)
        throw InputError(path, line_at(line_no),
                         "expected the column header '" + std::string(kTrajectoryHeader) + "', found " + shown(line));
      header_seen = true;
      continue;
    }
    if (line.empty()) throw InputError(path, line_at(line_no), "empty line");
    tr.rows.push_back(parse_row(path, line_no, line));
  }
  if (!header_seen) throw InputError(path, line_at(line_no + 1), "missing the column header line");
  // No rows is a plan that cuts nothing (every loop unreachable): kerf plan writes it, so it
  // is read (docs/formats.md); kerf check then fails its coverage, kerf-run refuses to run it.
  return tr;
}

void write_trajectory(PendingFile& file, const Trajectory& trajectory) {
  // Everything is validated before a byte is written.
  std::string piece = header(trajectory);
  for (size_t i = 0; i < trajectory.rows.size(); ++i) check_row(trajectory.rows[i], i);
  piece.reserve(kWritePiece + 256);
  for (const TrajectoryRow& r : trajectory.rows) {
    append_row(piece, r);
    if (piece.size() >= kWritePiece) {
      file.write(piece);
      piece.clear();
    }
  }
  file.write(piece);
}

void write_trajectory(const std::string& path, const Trajectory& trajectory) {
  // A row that cannot be written throws before the file is in place: the temporary goes.
  PendingFile file(path);
  write_trajectory(file, trajectory);
  file.commit();
}

}  // namespace kerf::formats
