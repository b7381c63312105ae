// DXF reader. Three passes:
//  1. A strict check of the group stream (structure, numbers, counts), because dxflib
//     accepts anything: it reads "nan" as 0, trusts vertex counts for allocation and
//     writes out of bounds on some malformed polylines. It also records every entity
//     (type, handle, layer, line, block) so errors and warnings can name them.
//  2. dxflib reads the entity data; processCodeValuePair ties each callback to the
//     record of pass 1 (dxflib completes an entity when the next group 0 arrives).
//  3. Model space is expanded through INSERTs into pieces in mm, flattened to the
//     chord tolerance, then chained and validated by finish_outline.
// Layer rule: an entity on layer "0" inside a block takes the layer of the INSERT
// that places it (recursively); the layer filter applies to that effective layer
// of each drawn entity, not to the INSERTs themselves.
// Fit-point-only SPLINEs are drawn as CAD programs draw them (geometry/fit_spline.hpp:
// ezdxf's fit_points_to_cad_cv): cubic, chord-length knots, end tangents from groups 12/13
// when given, else estimated. With the closed flag the first fit point is appended when
// the last does not repeat it, so the curve closes.
#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "formats/readers.hpp"
#include "geometry/fit_spline.hpp"
#include "geometry/flatten.hpp"

namespace kerf::formats {
namespace {

namespace g = kerf::geometry;
using g::Point;
using g::Polyline;

constexpr double kPi = std::numbers::pi;
// dxflib reads lines with fgets into 1024 bytes and would split longer ones.
constexpr size_t kMaxLineLength = 1000;
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;
constexpr int kMaxBlockDepth = 64;
// Limits that keep a small hostile file from expanding into gigabytes.
constexpr size_t kMaxPoints = 20'000'000;
constexpr size_t kMaxInserts = 1'000'000;
// Entities, block definitions and table records together (every "0" group). Each costs the
// scan and dxflib a few hundred bytes, so 2·10^6 stays under a gigabyte, far above the drawings
// people cut (tests/formats/limits_test.cpp).
constexpr size_t kMaxRecords = 2'000'000;
constexpr size_t kMaxListed = 10;
constexpr int kMaxSplineDegree = 25;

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

// A value shown in a message: printable, short.
std::string quote(std::string_view v) {
  std::string s = "'";
  for (size_t i = 0; i < v.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(v[i]);
    s += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (v.size() > 40) s += "...";
  return s + "'";
}

// ---------------------------------------------------------------------------------
// Pass 1: the group stream.

enum class Section { None, Header, Classes, Tables, Blocks, Entities, Objects, Other };

const char* section_name(Section s) {
  switch (s) {
    case Section::Header: return "HEADER";
    case Section::Classes: return "CLASSES";
    case Section::Tables: return "TABLES";
    case Section::Blocks: return "BLOCKS";
    case Section::Entities: return "ENTITIES";
    case Section::Objects: return "OBJECTS";
    case Section::Other: return "another";
    case Section::None: break;
  }
  return "no";
}

// One record per group 0 of the file, in file order (the same order dxflib sees).
struct Record {
  std::string type;
  size_t line = 0;
  Section section = Section::None;
  std::string handle;
  std::string layer = "0";
  std::string name;  // group 2: block name of BLOCK and INSERT
  int flags = 0;     // group 70
  int colour = 0;    // group 62; a LAYER with a negative colour is off
  bool paper_space = false;
  // Counts declared for dxflib's arrays (90 LWPOLYLINE, 72/73/74 SPLINE, 76 LEADER),
  // and the groups really present.
  std::map<int, long long> declared;
  size_t n10 = 0, n11 = 0, n40 = 0, n41 = 0;
};

std::string describe(const Record& r) {
  std::string s = r.type;
  if (!r.handle.empty()) s += " handle " + r.handle;
  s += " (line " + std::to_string(r.line) + ")";
  return s;
}

enum class ValueKind { Float, Int, Text };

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

// Parses like dxflib does for well-formed values (decimal, '.' or ','), and refuses
// what dxflib would silently turn into something else.
std::optional<double> parse_float(std::string_view v) {
  std::string s(trim(v));
  std::replace(s.begin(), s.end(), ',', '.');
  const char* b = s.data();
  const char* e = b + s.size();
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

struct BlockDef {
  size_t record = 0;
  std::vector<size_t> entities;
};

struct Scan {
  std::vector<Record> records;
  std::vector<size_t> model;             // entities of the ENTITIES section
  std::map<std::string, BlockDef> blocks;  // by upper-case name
  bool has_entities = false;
  std::set<std::string> layers;          // layers named by entities
  std::set<std::string> hidden_layers;   // upper-case names of frozen or off layers
};

bool is_sub_record(const std::string& type) { return type == "VERTEX" || type == "SEQEND"; }

class Scanner {
 public:
  Scanner(const std::string& file, const std::string& text) : file_(file), text_(text) {}

  Scan run() {
    if (text_.rfind("AutoCAD Binary DXF", 0) == 0)
      throw InputError(file_, "", "binary DXF is not supported: save the drawing as ASCII DXF");
    if (text_.empty()) throw InputError(file_, "", "the file is empty");
    // A UTF-8 byte order mark is harmless before "0"; dxflib reads it as group 0.
    if (text_.rfind("\xEF\xBB\xBF", 0) == 0) pos_ = 3;

    std::string_view code_line, value_line;
    bool first = true;
    while (next_line(code_line)) {
      const size_t line = line_;
      if (!next_line(value_line)) {
        if (trim(code_line).empty()) break;  // a blank last line
        truncated("group code " + quote(trim(code_line)) + " on line " + std::to_string(line) +
                  " has no value");
      }
      const int code = group_code(code_line, line);
      std::string_view value = value_line;
      while (!value.empty() && value.back() == '\r') value.remove_suffix(1);
      if (first && code != 999) {
        if (code != 0 || value != "SECTION")
          fail_line(line, "not a DXF file: it must start with group code 0 and SECTION, found " +
                              quote(trim(code_line)) + " and " + quote(value));
        first = false;
      }
      pair(code, value, line);
      if (eof_) break;
    }
    if (!eof_) {
      std::string where = "the file ends at line " + std::to_string(line_) + " without 0/EOF";
      if (section_ != Section::None) where += std::string(" inside section ") + section_name(section_);
      if (current_ && is_entity_section())
        where += ", in " + describe(scan_.records[*current_]);
      truncated(where);
    }
    std::string_view rest;
    while (next_line(rest))
      if (!trim(rest).empty()) fail_line(line_, "data after 0/EOF: " + quote(rest));
    build_containers();
    return std::move(scan_);
  }

 private:
  [[noreturn]] void fail_line(size_t line, const std::string& reason) {
    throw InputError(file_, "line " + std::to_string(line), reason);
  }
  [[noreturn]] void fail_record(const std::string& reason) {
    throw InputError(file_, describe(scan_.records[*current_]), reason);
  }
  [[noreturn]] void truncated(const std::string& detail) {
    throw InputError(file_, "", "truncated or damaged DXF: " + detail);
  }

  bool next_line(std::string_view& out) {
    if (pos_ >= text_.size()) return false;
    size_t end = text_.find('\n', pos_);
    if (end == std::string::npos) end = text_.size();
    out = std::string_view(text_).substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    if (out.size() > kMaxLineLength)
      fail_line(line_, "line is longer than " + std::to_string(kMaxLineLength) + " characters");
    for (char ch : out) {
      const unsigned char c = static_cast<unsigned char>(ch);
      if (c < 0x20 && c != '\t' && c != '\r') {
        if (text_.rfind("\xFF\xFE", 0) == 0 || text_.rfind("\xFE\xFF", 0) == 0)
          fail_line(1, "UTF-16 text: save the drawing as an ASCII (or UTF-8) DXF");
        std::ostringstream s;
        s << "binary data (byte 0x" << std::hex << static_cast<int>(c)
          << "): not an ASCII DXF file";
        fail_line(line_, s.str());
      }
    }
    return true;
  }

  int group_code(std::string_view raw, size_t line) {
    const std::string_view s = trim(raw);
    const auto v = parse_int(s);
    if (!v || s.empty() || s.front() == '+' || *v < 0 || *v > 1071)
      fail_line(line, "expected a group code (an integer from 0 to 1071), found " + quote(s));
    return static_cast<int>(*v);
  }

  bool is_entity_section() const {
    return section_ == Section::Entities || section_ == Section::Blocks;
  }
  bool checks_numbers() const { return is_entity_section() || section_ == Section::Header; }

  void pair(int code, std::string_view value, size_t line) {
    if (code == 999) return;
    if (expect_section_name_) {
      if (code != 2) fail_line(line, "SECTION without a name (group 2)");
      const std::string n(value);
      section_ = n == "HEADER"     ? Section::Header
                 : n == "CLASSES"  ? Section::Classes
                 : n == "TABLES"   ? Section::Tables
                 : n == "BLOCKS"   ? Section::Blocks
                 : n == "ENTITIES" ? Section::Entities
                 : n == "OBJECTS"  ? Section::Objects
                                   : Section::Other;
      if (section_ == Section::Entities) scan_.has_entities = true;
      expect_section_name_ = false;
      return;
    }
    if (code == 0) return start_record(value, line);
    // dxflib starts a new object at group 9 as at group 0: inside entities that would
    // cut one short, elsewhere it must not start one whose arrays we do not check.
    if (code == 9 && section_ != Section::Header &&
        (is_entity_section() || value == "LWPOLYLINE" || value == "SPLINE" || value == "LEADER"))
      fail_line(line, "group code 9 (a header variable) outside the HEADER section");
    if (!current_) fail_line(line, "group code " + std::to_string(code) + " before any group 0");
    Record& r = scan_.records[*current_];

    const ValueKind kind = kind_of(code);
    std::optional<long long> int_value;
    if (kind == ValueKind::Int || code == 90 || code == 72 || code == 73 || code == 74 ||
        code == 76) {
      int_value = parse_int(value);
      if (!int_value && (checks_numbers() || is_counted(r.type, code)))
        value_error(r, code, value, line, "is not an integer");
    } else if (kind == ValueKind::Float && checks_numbers()) {
      const auto f = parse_float(value);
      if (!f) value_error(r, code, value, line, "is not a decimal number");
      if (!std::isfinite(*f)) value_error(r, code, value, line, "is not a finite number");
    }

    switch (code) {
      case 5: r.handle = std::string(trim(value)); break;
      case 8: r.layer = std::string(value); break;
      case 2: r.name = std::string(value); break;
      case 70: if (int_value) r.flags = static_cast<int>(*int_value); break;
      case 62: if (int_value) r.colour = static_cast<int>(*int_value); break;
      case 67: r.paper_space = int_value && *int_value == 1; break;
      default: break;
    }
    count_groups(r, code, int_value, line);
  }

  [[noreturn]] void value_error(const Record& r, int code, std::string_view value, size_t line,
                                const std::string& what) {
    const std::string reason = "group " + std::to_string(code) + " on line " +
                               std::to_string(line) + " is " + quote(value) + ", which " + what;
    if (is_entity_section() && r.type != "SECTION") throw InputError(file_, describe(r), reason);
    fail_line(line, reason);
  }

  static bool is_counted(const std::string& type, int code) {
    return (type == "LWPOLYLINE" && code == 90) ||
           (type == "SPLINE" && (code == 72 || code == 73 || code == 74)) ||
           (type == "LEADER" && code == 76);
  }

  // dxflib sizes arrays from the declared counts and indexes them as groups arrive:
  // insist that counts come first, once, and match, so its arrays stay in bounds.
  void count_groups(Record& r, int code, std::optional<long long> v, size_t line) {
    auto declare = [&](int c) {
      if (r.declared.count(c))
        fail_record("group " + std::to_string(c) + " appears twice (line " +
                    std::to_string(line) + ")");
      r.declared[c] = *v;
    };
    auto need = [&](int c, const char* what) {
      if (!r.declared.count(c))
        fail_record(std::string(what) + " on line " + std::to_string(line) +
                    " comes before their count (group " + std::to_string(c) + ")");
    };
    if (r.type == "LWPOLYLINE") {
      if (code == 90) {
        if (r.n10 > 0) fail_record("vertex count (group 90) after the vertices");
        declare(90);
      } else if (code == 10 || code == 20 || code == 30 || code == 42) {
        need(90, "vertices");
        if (code == 10) ++r.n10;
        if (code == 42 && r.n10 == 0) fail_record("bulge (group 42) before the first vertex");
      }
    } else if (r.type == "SPLINE") {
      switch (code) {
        case 72: declare(72); break;
        case 73: declare(73); break;
        case 74: declare(74); break;
        case 40: need(72, "knots"); ++r.n40; break;
        case 10: need(73, "control points"); ++r.n10; break;
        case 20: case 30: need(73, "control points"); break;
        case 41: need(73, "weights"); ++r.n41; break;
        case 11: need(74, "fit points"); ++r.n11; break;
        case 21: case 31: need(74, "fit points"); break;
        default: break;
      }
    } else if (r.type == "LEADER") {
      if (code == 76) declare(76);
      if (code == 10 || code == 20 || code == 30) {
        need(76, "vertices");
        if (code == 10) ++r.n10;
      }
    }
  }

  void finish_record() {
    if (!current_) return;
    Record& r = scan_.records[*current_];
    auto check = [&](int c, size_t actual, const char* what) {
      const auto it = r.declared.find(c);
      const long long declared = it == r.declared.end() ? 0 : it->second;
      if (declared != static_cast<long long>(actual))
        fail_record("declares " + std::to_string(declared) + " " + what + " (group " +
                    std::to_string(c) + ") but has " + std::to_string(actual));
    };
    if (r.type == "LWPOLYLINE") check(90, r.n10, "vertices");
    if (r.type == "SPLINE") {
      check(72, r.n40, "knots");
      check(73, r.n10, "control points");
      if (r.declared.count(74)) check(74, r.n11, "fit points");
      if (r.n41 != 0 && r.n41 != r.n10)
        fail_record("has " + std::to_string(r.n41) + " weights for " + std::to_string(r.n10) +
                    " control points");
    }
    if (r.type == "LEADER") check(76, r.n10, "vertices");
  }

  void start_record(std::string_view value, size_t line) {
    finish_record();
    const std::string type(value);
    if (!type.empty() && type[0] == '$') fail_line(line, quote(type) + " is not an entity type");
    if (type == "SECTION") {
      if (section_ != Section::None)
        fail_line(line, std::string("SECTION inside section ") + section_name(section_) +
                            " (missing ENDSEC)");
      expect_section_name_ = true;
    } else if (type == "ENDSEC") {
      if (section_ == Section::None) fail_line(line, "ENDSEC outside any section");
      if (block_) fail_line(line, "ENDSEC inside a block (missing ENDBLK)");
    } else if (type == "EOF") {
      if (section_ != Section::None)
        truncated(std::string("0/EOF on line ") + std::to_string(line) + " inside section " +
                  section_name(section_) + " (missing ENDSEC)");
      eof_ = true;
    } else if (section_ == Section::None) {
      fail_line(line, quote(type) + " outside any section");
    } else if (section_ == Section::Blocks) {
      if (type == "BLOCK" && block_) fail_line(line, "BLOCK inside a block (missing ENDBLK)");
      if (type == "ENDBLK" && !block_) fail_line(line, "ENDBLK without BLOCK");
      if (type != "BLOCK" && type != "ENDBLK" && !block_)
        fail_line(line, quote(type) + " in the BLOCKS section outside BLOCK ... ENDBLK");
    }
    if (scan_.records.size() >= kMaxRecords)
      fail_line(line, "more than " + std::to_string(kMaxRecords) + " entities and table records (kerf's limit)");
    Record r;
    r.type = type;
    r.line = line;
    r.section = section_;
    scan_.records.push_back(std::move(r));
    current_ = scan_.records.size() - 1;
    if (section_ == Section::Blocks) {
      if (type == "BLOCK") block_ = *current_;
      else if (type == "ENDBLK") block_.reset();
      else if (block_) block_of_.emplace_back(*current_, *block_);
    }
    if (type == "ENDSEC") section_ = Section::None;
  }

  void build_containers() {
    const auto& rs = scan_.records;
    std::map<size_t, std::string> block_key;
    for (size_t i = 0; i < rs.size(); ++i) {
      if (rs[i].type != "BLOCK") continue;
      const std::string key = upper(rs[i].name);
      if (key.empty()) throw InputError(file_, describe(rs[i]), "block without a name");
      if (scan_.blocks.count(key))
        throw InputError(file_, describe(rs[i]), "block " + quote(rs[i].name) + " is defined twice");
      scan_.blocks[key].record = i;
      block_key[i] = key;
    }
    for (const auto& [rec, blk] : block_of_) {
      if (is_sub_record(rs[rec].type)) continue;
      scan_.blocks[block_key[blk]].entities.push_back(rec);
      scan_.layers.insert(rs[rec].layer);
    }
    // LAYER table entries: frozen (70 bit 1) or off (negative 62) layers are not drawn.
    for (const Record& r : rs)
      if (r.section == Section::Tables && r.type == "LAYER" && ((r.flags & 1) || r.colour < 0))
        scan_.hidden_layers.insert(upper(r.name));
    for (size_t i = 0; i < rs.size(); ++i) {
      if (rs[i].section != Section::Entities) continue;
      const std::string& t = rs[i].type;
      if (is_sub_record(t) || t == "ENDSEC") continue;
      scan_.model.push_back(i);
      scan_.layers.insert(rs[i].layer);
    }
  }

  const std::string& file_;
  const std::string& text_;
  size_t pos_ = 0;
  size_t line_ = 0;
  Scan scan_;
  Section section_ = Section::None;
  bool expect_section_name_ = false;
  bool eof_ = false;
  std::optional<size_t> current_;
  std::optional<size_t> block_;
  std::vector<std::pair<size_t, size_t>> block_of_;  // (entity record, BLOCK record)
};

// ---------------------------------------------------------------------------------
// Pass 2: dxflib.

using Ext = std::array<double, 3>;
struct LineE { Point a, b; };
struct ArcE { Point c; double r, a0, a1; bool circle; Ext ext; };
struct EllipseE { Point c, major; double ratio, t0, t1; Ext ext; };
struct Vtx { Point p; double bulge; };
struct PolyE { int flags; Ext ext; std::vector<Vtx> v; };
struct VertexE { Vtx v; };
struct SplineE {
  int degree, flags;
  Point t0, t1;
  std::vector<Point> control, fit;
  std::vector<double> weights, knots;
};
struct InsertE {
  std::string name;
  Point at;
  double sx, sy, angle;
  int cols, rows;
  double col_sp, row_sp;
  Ext ext;
};
struct BlockE { Point base; int flags; };
using Data = std::variant<std::monostate, LineE, ArcE, EllipseE, PolyE, VertexE, SplineE, InsertE,
                          BlockE>;

class Collector : public DL_CreationAdapter {
 public:
  explicit Collector(const std::vector<Record>& records)
      : records_(records), data_(records.size()) {}

  std::vector<Data>& data() { return data_; }
  std::optional<int> insunits() const { return insunits_; }
  const std::optional<std::string>& mismatch() const { return mismatch_; }
  size_t groups0() const { return started_; }

  void processCodeValuePair(unsigned int code, const std::string&) override {
    if (code == 0) ++started_;
  }
  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") insunits_ = value;
  }
  void addBlock(const DL_BlockData& d) override {
    if (Data* s = slot({"BLOCK"})) *s = BlockE{{d.bpx, d.bpy}, d.flags};
  }
  void addLine(const DL_LineData& d) override {
    if (Data* s = slot({"LINE"})) *s = LineE{{d.x1, d.y1}, {d.x2, d.y2}};
  }
  void addArc(const DL_ArcData& d) override {
    if (Data* s = slot({"ARC"})) *s = ArcE{{d.cx, d.cy}, d.radius, d.angle1, d.angle2, false, ext()};
  }
  void addCircle(const DL_CircleData& d) override {
    if (Data* s = slot({"CIRCLE"})) *s = ArcE{{d.cx, d.cy}, d.radius, 0, 360, true, ext()};
  }
  void addEllipse(const DL_EllipseData& d) override {
    if (Data* s = slot({"ELLIPSE"}))
      *s = EllipseE{{d.cx, d.cy}, {d.mx, d.my}, d.ratio, d.angle1, d.angle2, ext()};
  }
  void addPolyline(const DL_PolylineData& d) override {
    if (Data* s = slot({"LWPOLYLINE", "POLYLINE"})) *s = PolyE{d.flags, ext(), {}};
  }
  void addVertex(const DL_VertexData& d) override {
    Data* s = slot({"LWPOLYLINE", "VERTEX"});
    if (!s) return;
    const Vtx v{{d.x, d.y}, d.bulge};
    if (auto* p = std::get_if<PolyE>(s)) p->v.push_back(v);
    else *s = VertexE{v};
  }
  void addSpline(const DL_SplineData& d) override {
    if (Data* s = slot({"SPLINE"}))
      *s = SplineE{static_cast<int>(d.degree), d.flags, {d.tangentStartX, d.tangentStartY},
                   {d.tangentEndX, d.tangentEndY}, {}, {}, {}, {}};
  }
  // dxflib may replay arrays left over from an earlier SPLINE when a count group is
  // missing: take no more than the groups pass 1 saw in this one.
  void addControlPoint(const DL_ControlPointData& d) override {
    if (SplineE* sp = spline(); sp && sp->control.size() < records_[last()].n10) {
      sp->control.push_back({d.x, d.y});
      sp->weights.push_back(d.w);
    }
  }
  void addFitPoint(const DL_FitPointData& d) override {
    if (SplineE* sp = spline(); sp && sp->fit.size() < records_[last()].n11)
      sp->fit.push_back({d.x, d.y});
  }
  void addKnot(const DL_KnotData& d) override {
    if (SplineE* sp = spline(); sp && sp->knots.size() < records_[last()].n40)
      sp->knots.push_back(d.k);
  }
  void addInsert(const DL_InsertData& d) override {
    if (Data* s = slot({"INSERT"}))
      *s = InsertE{d.name, {d.ipx, d.ipy}, d.sx, d.sy, d.angle, d.cols, d.rows, d.colSp, d.rowSp,
                   ext()};
  }

 private:
  // dxflib hands over an entity when the group 0 after it arrives.
  size_t last() const { return started_ - 2; }

  Data* slot(std::initializer_list<const char*> types) {
    if (started_ < 2 || last() >= records_.size()) {
      if (!mismatch_) mismatch_ = "dxflib reported an entity outside the records";
      return nullptr;
    }
    const Record& r = records_[last()];
    for (const char* t : types)
      if (r.type == t) return &data_[last()];
    if (!mismatch_) mismatch_ = "dxflib and the structure check disagree at " + describe(r);
    return nullptr;
  }
  SplineE* spline() {
    if (started_ < 2 || last() >= records_.size()) return nullptr;
    return std::get_if<SplineE>(&data_[last()]);
  }
  Ext ext() {
    const double* d = getExtrusion()->getDirection();
    return {d[0], d[1], d[2]};
  }

  const std::vector<Record>& records_;
  std::vector<Data> data_;
  size_t started_ = 0;
  std::optional<int> insunits_;
  std::optional<std::string> mismatch_;
};

// ---------------------------------------------------------------------------------
// Pass 3: geometry.

// p -> (a x + b y + tx, c x + d y + ty)
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, tx = 0, ty = 0;

  Point apply(Point p) const { return {a * p.x + b * p.y + tx, c * p.x + d * p.y + ty}; }
  // this after o
  Affine after(const Affine& o) const {
    return {a * o.a + b * o.c, a * o.b + b * o.d, c * o.a + d * o.c, c * o.b + d * o.d,
            a * o.tx + b * o.ty + tx, c * o.tx + d * o.ty + ty};
  }
  // Largest singular value: how much a local distance can grow.
  double stretch() const {
    const double s = 0.5 * (a * a + b * b + c * c + d * d);
    const double det = a * d - b * c;
    return std::sqrt(s + std::sqrt(std::max(0.0, s * s - det * det)));
  }
  static Affine translate(Point t) { return {1, 0, 0, 1, t.x, t.y}; }
  static Affine scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
  static Affine rotate(double rad) {
    const double cs = std::cos(rad), sn = std::sin(rad);
    return {cs, -sn, sn, cs, 0, 0};
  }
};

// Object coordinate systems parallel to the XY plane: +Z is the identity, -Z mirrors
// x (the arbitrary axis algorithm gives Ax = (-1, 0, 0), Ay = (0, 1, 0)).
std::optional<Affine> ocs(const Ext& e) {
  const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  if (!(n > 0)) return Affine{};
  if (std::hypot(e[0], e[1]) > 1e-9 * n) return std::nullopt;
  return e[2] > 0 ? Affine{} : Affine::scale(-1, 1);
}

void append_bulge(Polyline& out, Point a, Point b, double bulge, double tol) {
  const double c = g::distance(a, b);
  if (c == 0) return;
  if (std::abs(bulge) < 1e-12) {
    out.push_back(b);
    return;
  }
  const double theta = 4 * std::atan(bulge);
  const double r = c * (1 + bulge * bulge) / (4 * std::abs(bulge));
  const Point left{-(b.y - a.y) / c, (b.x - a.x) / c};
  const Point centre = 0.5 * (a + b) + (c * (1 - bulge * bulge) / (4 * bulge)) * left;
  Polyline arc = g::flatten_arc(centre, r, std::atan2(a.y - centre.y, a.x - centre.x), theta, tol);
  arc.back() = b;
  out.insert(out.end(), arc.begin() + 1, arc.end());
}

struct UnitCode {
  int code;
  const char* name;
  double mm;
};
// $INSUNITS codes with an exact definition (the US survey units are 1200/3937 m per ft).
constexpr UnitCode kUnitCodes[] = {
    {1, "in", 25.4}, {2, "ft", 304.8}, {3, "mi", 1609344.0}, {4, "mm", 1.0}, {5, "cm", 10.0},
    {6, "m", 1000.0}, {7, "km", 1e6}, {8, "microinch", 25.4e-6}, {9, "mil", 0.0254},
    {10, "yd", 914.4}, {11, "angstrom", 1e-7}, {12, "nm", 1e-6}, {13, "um", 1e-3},
    {14, "dm", 100.0}, {15, "dam", 1e4}, {16, "hm", 1e5}, {17, "Gm", 1e12},
    {18, "au", 149597870700e3}, {19, "ly", 9460730472580800e3},
    {20, "pc", 149597870700e3 * 648000 / kPi}, {21, "US survey ft", 1200.0 / 3937.0 * 1000.0},
    {22, "US survey in", 100.0 / 3937.0 * 1000.0}, {23, "US survey yd", 3600.0 / 3937.0 * 1000.0},
    {24, "US survey mi", 6336000.0 / 3937.0 * 1000.0}};

// The innermost kMaxListed blocks of a nesting, then "...", so that a message about an entity
// 64 blocks deep stays one readable line (tests/bad/dxf/block_nesting_10000_deep.dxf).
std::string innermost_blocks(const std::string& via) {
  static const std::string kStep = ", in block ";
  size_t at = 0;
  for (size_t i = 0; i < kMaxListed; ++i) {
    at = via.find(kStep, at + 1);
    if (at == std::string::npos) return via;
  }
  return via.substr(0, at) + ", in ...";
}

struct Context {
  Affine m;           // entity coordinates to mm
  std::string layer;  // the INSERT's effective layer, for entities on layer "0"
  std::string via;    // ", in block X (INSERT handle H)..."
  int depth = 0;
};

class Builder {
 public:
  Builder(const std::string& file, const ReadOptions& options, const Scan& scan,
          const std::vector<Data>& data, Drawing& drawing)
      : file_(file), opt_(options), scan_(scan), data_(data), drawing_(drawing) {
    for (const std::string& l : options.layers) keep_.insert(upper(l));
  }

  std::vector<g::Piece> run(const Affine& units) {
    walk(scan_.model, Context{units, "", "", 0}, true);
    report();
    return std::move(pieces_);
  }

  bool nothing_kept() const { return kept_layers_.empty(); }
  // "LINE line 9, SPLINE handle 2F": the entities skipped as zero length.
  std::string degenerate_summary() const {
    std::string s;
    for (const auto& [t, ids] : degenerate_) s += (s.empty() ? "" : "; ") + t + " " + list(ids);
    return s;
  }

  std::string skipped_summary() const {
    std::string s;
    for (const auto& [t, ids] : unsupported_)
      s += (s.empty() ? "" : ", ") + std::to_string(ids.size()) + " " + t;
    return s;
  }

 private:
  const Record& rec(size_t id) const { return scan_.records[id]; }

  std::string where(size_t id, const std::string& layer, const Context& ctx) const {
    return describe(rec(id)) + " on layer " + layer + ctx.via;
  }

  [[noreturn]] void fail(size_t id, const std::string& layer, const Context& ctx,
                         const std::string& reason) const {
    throw InputError(file_, where(id, layer, ctx), reason);
  }

  // Each record once, however many times its block is inserted; sets keep file order.
  using Bag = std::map<std::string, std::set<size_t>>;
  void note(Bag& bag, const std::string& key, size_t id) { bag[key].insert(id); }

  void walk(const std::vector<size_t>& ids, const Context& ctx, bool model_space) {
    for (size_t id : ids) {
      const Record& r = rec(id);
      if (model_space && r.paper_space) {
        note(paper_, "paper space", id);
        continue;
      }
      const std::string& layer = (r.layer == "0" && !ctx.layer.empty()) ? ctx.layer : r.layer;
      if (r.type == "INSERT") {
        insert(id, layer, ctx);
        continue;
      }
      if (!keep_.empty() && !keep_.count(upper(layer))) {
        note(filtered_, layer, id);
        continue;
      }
      // What the drawing does not show is not cut, unless --layer names it.
      if (keep_.empty() && scan_.hidden_layers.count(upper(layer))) {
        note(hidden_, layer, id);
        continue;
      }
      kept_layers_.insert(upper(layer));
      entity(id, layer, ctx);
    }
  }

  void entity(size_t id, const std::string& layer, const Context& ctx) {
    const Record& r = rec(id);
    const Data& d = data_[id];
    const std::string& t = r.type;
    const bool supported = t == "LINE" || t == "ARC" || t == "CIRCLE" || t == "ELLIPSE" ||
                           t == "LWPOLYLINE" || t == "POLYLINE" || t == "SPLINE";
    if (!supported) {
      note(unsupported_, t, id);
      return;
    }
    if (std::holds_alternative<std::monostate>(d))
      fail(id, layer, ctx, "dxflib could not read this entity");
    if (const auto* l = std::get_if<LineE>(&d)) {
      emit(id, layer, ctx, ctx.m, {l->a, l->b}, false);
    } else if (const auto* a = std::get_if<ArcE>(&d)) {
      arc(id, layer, ctx, *a);
    } else if (const auto* e = std::get_if<EllipseE>(&d)) {
      ellipse(id, layer, ctx, *e);
    } else if (const auto* p = std::get_if<PolyE>(&d)) {
      polyline(id, layer, ctx, *p);
    } else if (const auto* s = std::get_if<SplineE>(&d)) {
      spline(id, layer, ctx, *s);
    }
  }

  // Returns the entity frame with its OCS, or nullopt (and a warning) if the entity
  // is not parallel to the XY plane.
  std::optional<Affine> frame(size_t id, const Context& ctx, const Ext& e) {
    const auto o = ocs(e);
    if (!o) {
      note(tilted_, rec(id).type, id);
      return std::nullopt;
    }
    return ctx.m.after(*o);
  }

  double local_tol(const Affine& m) const { return opt_.tol.chord / m.stretch(); }

  void check_size(size_t id, const std::string& layer, const Context& ctx, const Affine& m,
                  double length, const char* what) const {
    const double mm = length * m.stretch();
    if (!(mm <= opt_.tol.max_coordinate))
      fail(id, layer, ctx, std::string(what) + " of " + num(mm) + " mm is absurdly large");
  }

  void arc(size_t id, const std::string& layer, const Context& ctx, const ArcE& a) {
    const auto m = frame(id, ctx, a.ext);
    if (!m) return;
    if (!(a.r > 0)) fail(id, layer, ctx, "radius " + num(a.r) + " is not positive");
    check_size(id, layer, ctx, *m, a.r, "radius");
    double sweep = a.a1 - a.a0;
    if (!a.circle) {
      sweep = std::fmod(sweep, 360.0);
      if (sweep <= 1e-12) sweep += 360.0;  // equal angles: AutoCAD draws a full circle
    }
    const bool full = std::abs(sweep - 360.0) < 1e-9;
    budget(id, layer, ctx, sweep * kPi / 180 / g::arc_step(a.r, local_tol(*m)));
    Polyline pts = g::flatten_arc(a.c, a.r, a.a0 * kPi / 180, sweep * kPi / 180, local_tol(*m));
    if (full) pts.back() = pts.front();
    emit(id, layer, ctx, *m, std::move(pts), full);
  }

  void ellipse(size_t id, const std::string& layer, const Context& ctx, const EllipseE& e) {
    auto m = frame(id, ctx, e.ext);
    if (!m) return;
    const double major = g::norm(e.major);
    if (!(major > 0)) fail(id, layer, ctx, "major axis has zero length");
    if (!(e.ratio > 0 && e.ratio <= 1 + 1e-9))
      fail(id, layer, ctx, "axis ratio " + num(e.ratio) + " is not in (0, 1]");
    check_size(id, layer, ctx, *m, major, "major axis");
    // Centre and axis are in world coordinates; a -Z extrusion only turns the
    // parameter direction, which is a mirror about the major axis.
    m = ctx.m;
    if (e.ext[2] < 0) {
      const Point u = (1.0 / major) * e.major;
      const Affine refl{2 * u.x * u.x - 1, 2 * u.x * u.y, 2 * u.x * u.y, 2 * u.y * u.y - 1, 0, 0};
      m = ctx.m.after(Affine::translate(e.c)).after(refl).after(Affine::translate(-1.0 * e.c));
    }
    double t0 = e.t0, t1 = e.t1;
    while (t1 <= t0) t1 += 2 * kPi;
    while (t1 - t0 > 2 * kPi + 1e-12) t1 -= 2 * kPi;
    const bool full = std::abs(t1 - t0 - 2 * kPi) < 1e-9;
    // flatten_ellipse sizes its uniform parameter step for the radius b^2/a, but the
    // sagitta of a step dt is at most a dt^2 / 8 (at the ends of the major axis, where
    // the speed is b): asking for tol * (b/a)^2 gives the step that keeps it within tol.
    const double ratio = std::min(e.ratio, 1.0);
    budget(id, layer, ctx, (t1 - t0) / g::arc_step(major, local_tol(*m)));
    Polyline pts = g::flatten_ellipse(e.c, e.major, ratio, t0, t1, local_tol(*m) * ratio * ratio);
    if (full) pts.back() = pts.front();
    emit(id, layer, ctx, *m, std::move(pts), full);
  }

  void polyline(size_t id, const std::string& layer, const Context& ctx, const PolyE& p) {
    const Record& r = rec(id);
    std::vector<Vtx> v = p.v;
    bool world = false;
    if (r.type == "POLYLINE") {
      if (p.flags & (16 | 64)) {
        note(unsupported_, "POLYLINE mesh", id);
        return;
      }
      world = (p.flags & 8) != 0;  // 3D polyline: world coordinates, z dropped
      if (world) note(flattened3d_, "3D POLYLINE", id);
      // Vertices follow as VERTEX records; spline frame points (flag 16) are not drawn.
      for (size_t j = id + 1; j < scan_.records.size() && rec(j).type == "VERTEX"; ++j) {
        if (rec(j).flags & 16) continue;
        if (const auto* vx = std::get_if<VertexE>(&data_[j])) v.push_back(vx->v);
      }
    }
    const auto m = world ? std::optional<Affine>(ctx.m) : frame(id, ctx, p.ext);
    if (!m) return;
    bool closed = (p.flags & 1) != 0;
    if (closed && v.size() > 1 && v.front().p == v.back().p) v.pop_back();
    if (v.size() < 2) {
      note(degenerate_, r.type, id);
      return;
    }
    for (size_t i = 0; i + 1 < v.size() || (closed && i < v.size()); ++i) {
      const Vtx& a = v[i];
      const Vtx& b = v[(i + 1) % v.size()];
      if (std::abs(a.bulge) >= 1e-12)
        check_size(id, layer, ctx, *m,
                   g::distance(a.p, b.p) * (1 + a.bulge * a.bulge) / (4 * std::abs(a.bulge)),
                   "arc radius");
    }
    const double tol = local_tol(*m);
    double estimate = static_cast<double>(v.size());
    for (size_t i = 0; i + 1 < v.size() || (closed && i < v.size()); ++i) {
      const double b = v[i].bulge, c = g::distance(v[i].p, v[(i + 1) % v.size()].p);
      if (std::abs(b) >= 1e-12 && c > 0)
        estimate += 4 * std::atan(std::abs(b)) / g::arc_step(c * (1 + b * b) / (4 * std::abs(b)), tol);
    }
    budget(id, layer, ctx, estimate);
    Polyline pts{v[0].p};
    const size_t segs = closed ? v.size() : v.size() - 1;
    for (size_t i = 0; i < segs; ++i) append_bulge(pts, v[i].p, v[(i + 1) % v.size()].p, v[i].bulge, tol);
    if (closed) pts.push_back(pts.front());
    emit(id, layer, ctx, *m, std::move(pts), closed);
  }

  void spline(size_t id, const std::string& layer, const Context& ctx, const SplineE& s) {
    const Affine& m = ctx.m;
    const double tol = local_tol(m);
    for (Point p : s.control) check_size(id, layer, ctx, m, g::norm(p), "control point distance");
    for (Point p : s.fit) check_size(id, layer, ctx, m, g::norm(p), "fit point distance");
    Polyline pts;
    if (!s.control.empty()) {
      if (s.degree < 1 || s.degree > kMaxSplineDegree)
        fail(id, layer, ctx, "bad spline data: degree " + std::to_string(s.degree));
      // Heuristic bound for flatten_nurbs: the curve is no longer and turns no more
      // than its control polygon.
      double polygon = 0;
      for (size_t i = 1; i < s.control.size(); ++i) polygon += g::distance(s.control[i - 1], s.control[i]);
      const double n = static_cast<double>(s.control.size());
      budget(id, layer, ctx, n + std::sqrt(polygon * kPi * n / tol));
      std::vector<double> w = s.weights;
      if (std::all_of(w.begin(), w.end(), [](double x) { return x == 1.0; })) w.clear();
      try {
        pts = g::flatten_nurbs(s.degree, s.knots, s.control, w, tol);
      } catch (const std::invalid_argument& e) {
        fail(id, layer, ctx, std::string("bad spline data: ") + e.what());
      }
    } else {
      pts = fit_spline(id, layer, ctx, s, tol);
    }
    emit(id, layer, ctx, m, std::move(pts), false);
  }

  Polyline fit_spline(size_t id, const std::string& layer, const Context& ctx, const SplineE& s,
                      double tol) {
    std::vector<Point> fit = s.fit;
    const bool closed = (s.flags & 1) != 0;
    if (closed && fit.size() > 2 && !(fit.front() == fit.back())) fit.push_back(fit.front());
    note(fitted_, "SPLINE", id);
    g::CubicBSpline b;
    try {
      b = g::cad_fit_spline(fit, s.t0, s.t1);
    } catch (const std::invalid_argument& e) {
      fail(id, layer, ctx, std::string("bad spline data: no control points, and ") + e.what());
    }
    double polygon = 0;
    for (size_t i = 1; i < b.control.size(); ++i) polygon += g::distance(b.control[i - 1], b.control[i]);
    const double n = static_cast<double>(b.control.size());
    budget(id, layer, ctx, n + std::sqrt(polygon * kPi * n / tol));
    return g::flatten_nurbs(3, b.knots, b.control, {}, tol);
  }

  void insert(size_t id, const std::string& layer, const Context& ctx) {
    const auto* ins = std::get_if<InsertE>(&data_[id]);
    if (!ins) fail(id, layer, ctx, "INSERT without a block name");
    const auto blk = scan_.blocks.find(upper(ins->name));
    if (blk == scan_.blocks.end())
      fail(id, layer, ctx, "block " + quote(ins->name) + " is not defined");
    const auto* def = std::get_if<BlockE>(&data_[blk->second.record]);
    const Point base = def ? def->base : Point{};
    if (def && (def->flags & 4))
      fail(id, layer, ctx, "block " + quote(ins->name) + " is an external reference (xref)");
    if (std::find(stack_.begin(), stack_.end(), blk->first) != stack_.end()) {
      std::string path;
      for (const std::string& k : stack_) path += k + " -> ";
      fail(id, layer, ctx, "block " + quote(ins->name) + " inserts itself (" + path + blk->first + ")");
    }
    if (ctx.depth >= kMaxBlockDepth)
      fail(id, layer, ctx, "blocks nested deeper than " + std::to_string(kMaxBlockDepth));
    if (ins->sx == 0 || ins->sy == 0) fail(id, layer, ctx, "scale factor is zero");
    const int cols = std::max(ins->cols, 1), rows = std::max(ins->rows, 1);
    inserts_ += static_cast<size_t>(cols) * static_cast<size_t>(rows);
    if (inserts_ > kMaxInserts)
      fail(id, layer, ctx, "the drawing expands to more than " + std::to_string(kMaxInserts) +
                               " block references");
    const auto o = ocs(ins->ext);
    if (!o) {
      note(tilted_, "INSERT", id);
      return;
    }
    stack_.push_back(blk->first);
    const Affine place = ctx.m.after(*o).after(Affine::translate(ins->at))
                             .after(Affine::rotate(ins->angle * kPi / 180));
    const Affine local = Affine::scale(ins->sx, ins->sy).after(Affine::translate(-1.0 * base));
    for (int cc = 0; cc < cols; ++cc)
      for (int rr = 0; rr < rows; ++rr) {
        Context child;
        child.m = place.after(Affine::translate({cc * ins->col_sp, rr * ins->row_sp})).after(local);
        child.layer = layer;
        child.via = innermost_blocks(", in block " + ins->name + " (" + describe(rec(id)) + ")" + ctx.via);
        child.depth = ctx.depth + 1;
        walk(blk->second.entities, child, false);
      }
    stack_.pop_back();
  }

  // Refuses, before flattening, an entity that would take the drawing past kMaxPoints.
  void budget(size_t id, const std::string& layer, const Context& ctx, double estimate) const {
    if (!(static_cast<double>(points_) + estimate <= static_cast<double>(kMaxPoints)))
      fail(id, layer, ctx, "the drawing flattens to more than " + std::to_string(kMaxPoints) +
                               " points at this chord tolerance");
  }

  void emit(size_t id, const std::string& layer, const Context& ctx, const Affine& m,
            Polyline pts, bool closed) {
    points_ += pts.size();
    if (points_ > kMaxPoints)
      fail(id, layer, ctx, "the drawing flattens to more than " + std::to_string(kMaxPoints) +
                               " points");
    for (Point& p : pts) {
      p = m.apply(p);
      if (!g::is_finite(p)) fail(id, layer, ctx, "a coordinate is not a finite number");
      if (std::abs(p.x) > opt_.tol.max_coordinate || std::abs(p.y) > opt_.tol.max_coordinate)
        fail(id, layer, ctx, "coordinate (" + num(p.x) + ", " + num(p.y) + ") mm is absurdly large");
    }
    if (!closed) {
      const Point first = pts.front();
      if (std::all_of(pts.begin(), pts.end(),
                      [&](Point p) { return g::distance(p, first) <= opt_.tol.join; })) {
        note(degenerate_, rec(id).type, id);
        return;
      }
    }
    pieces_.push_back({std::move(pts), where(id, layer, ctx)});
  }

  std::string list(const std::set<size_t>& ids) const {
    const bool all_handles =
        std::all_of(ids.begin(), ids.end(), [&](size_t id) { return !rec(id).handle.empty(); });
    std::string s = !all_handles ? "" : ids.size() == 1 ? "handle " : "handles ";
    size_t i = 0;
    for (auto it = ids.begin(); it != ids.end() && i < kMaxListed; ++it, ++i) {
      const Record& r = rec(*it);
      if (i) s += ", ";
      if (all_handles) s += r.handle;
      else s += r.handle.empty() ? "line " + std::to_string(r.line) : "handle " + r.handle;
    }
    if (ids.size() > kMaxListed) s += " and " + std::to_string(ids.size() - kMaxListed) + " more";
    return s;
  }

  void summarize(const Bag& bag, const std::string& verb,
                 const std::string& why) {
    for (const auto& [key, ids] : bag) {
      drawing_.warnings.push_back(verb + " " + std::to_string(ids.size()) + " " + key +
                                  (ids.size() == 1 ? " entity" : " entities") + " (" +
                                  list(ids) + ")" + why);
    }
  }

  // "N entities on A (n), B (m)": a bag of entities by layer.
  static std::string per_layer(const Bag& bag, const std::string& on = "on") {
    size_t n = 0;
    std::string layers;
    for (const auto& [l, ids] : bag) {
      n += ids.size();
      layers += (layers.empty() ? "" : ", ") + l + " (" + std::to_string(ids.size()) + ")";
    }
    return std::to_string(n) + " entities " + on + " " + layers;
  }

  void report() {
    summarize(unsupported_, "skipped", ": not cuttable geometry");
    summarize(paper_, "skipped", ": only model space is read");
    summarize(tilted_, "skipped", ": not parallel to the XY plane");
    summarize(degenerate_, "skipped", ": zero length or fewer than two vertices");
    summarize(flattened3d_, "read", " onto the XY plane, dropping z");
    summarize(fitted_, "interpolated", ": the cubic through the fit points as CAD programs draw it (no control points)");
    if (!filtered_.empty())
      drawing_.warnings.push_back("layer filter skipped " + per_layer(filtered_));
    if (!hidden_.empty())
      drawing_.warnings.push_back("skipped " + per_layer(hidden_, "on frozen or off layers:") +
                                  "; name a layer with --layer to cut it");
    for (const std::string& l : opt_.layers)
      if (!kept_layers_.count(upper(l)))
        drawing_.warnings.push_back("layer filter: no entities on layer " + l);
  }

  const std::string& file_;
  const ReadOptions& opt_;
  const Scan& scan_;
  const std::vector<Data>& data_;
  Drawing& drawing_;
  std::set<std::string> keep_;
  std::set<std::string> kept_layers_;
  std::vector<g::Piece> pieces_;
  std::vector<std::string> stack_;
  size_t points_ = 0;
  size_t inserts_ = 0;
  Bag unsupported_, paper_, tilted_, degenerate_, flattened3d_, fitted_, filtered_, hidden_;
};

std::string read_text(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a drawing");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) throw InputError(path, "", "the file is larger than 1 GiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot be read: ") + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "read error");
  return s.str();
}

// Sets drawing units and returns mm per drawing unit.
double resolve_units(const std::string& path, const ReadOptions& options,
                     std::optional<int> insunits, Drawing& drawing) {
  if (insunits && *insunits != 0) {
    for (const UnitCode& u : kUnitCodes) {
      if (u.code != *insunits) continue;
      drawing.units = std::string(u.name) + " ($INSUNITS " + std::to_string(u.code) + ")";
      if (options.units)
        drawing.warnings.push_back("the unit option '" + *options.units + "' is ignored: the drawing is in " +
                                   drawing.units);
      return u.mm;
    }
  }
  const std::string what = !insunits        ? "no $INSUNITS"
                           : *insunits == 0 ? "$INSUNITS 0, unitless"
                                            : "unknown $INSUNITS " + std::to_string(*insunits);
  if (options.units) {
    const auto mm = mm_per_named_unit(*options.units);
    if (!mm) throw InputError(path, "", "unknown unit '" + *options.units + "' (use mm, cm, m, in or ft)");
    drawing.units = *options.units + " (from the options; " + what + ")";
    drawing.warnings.push_back("the drawing has " + what + ": using " + *options.units +
                               " from the options");
    return *mm;
  }
  drawing.units = "mm (assumed: " + what + ")";
  drawing.warnings.push_back("the drawing has " + what + ": assumed mm");
  return 1.0;
}

}  // namespace

Drawing read_dxf(const std::string& path, const ReadOptions& options) {
  const auto& tol = options.tol;
  if (!(tol.chord > 0 && std::isfinite(tol.chord) && tol.join >= 0 && std::isfinite(tol.join) &&
        tol.max_coordinate > 0))
    throw InputError(path, "options", "chord and join tolerances must be positive finite numbers");
  const std::string text = read_text(path);
  const Scan scan = Scanner(path, text).run();

  Collector collector(scan.records);
  {
    DL_Dxf dxf;
    if (!dxf.in(path, &collector)) throw InputError(path, "", "dxflib cannot open the file");
  }
  if (collector.mismatch()) throw InputError(path, "", *collector.mismatch());
  if (collector.groups0() < scan.records.size())
    throw InputError(path, "", "dxflib read fewer entities than the structure check found");

  Drawing drawing;
  drawing.path = path;
  drawing.format = "dxf";
  drawing.mm_per_unit = resolve_units(path, options, collector.insunits(), drawing);

  if (!scan.has_entities) throw InputError(path, "", "the drawing has no ENTITIES section");
  if (scan.model.empty()) throw InputError(path, "", "the drawing is empty: no entities");

  Builder builder(path, options, scan, collector.data(), drawing);
  std::vector<g::Piece> pieces = builder.run(Affine::scale(drawing.mm_per_unit, drawing.mm_per_unit));
  if (pieces.empty()) {
    if (!options.layers.empty() && builder.nothing_kept()) {
      std::string want, have;
      for (const std::string& l : options.layers) want += (want.empty() ? "" : ", ") + l;
      for (const std::string& l : scan.layers) have += (have.empty() ? "" : ", ") + l;
      throw InputError(path, "", "no entities on layer(s) " + want + "; the drawing has " + have);
    }
    const std::string skipped = builder.skipped_summary();
    if (const std::string degenerate = builder.degenerate_summary(); !degenerate.empty())
      throw InputError(path, "", "nothing to cut: every curve has zero length or fewer than two vertices (" +
                                     degenerate + ")");
    throw InputError(path, "",
                     "nothing to cut: no LINE, ARC, CIRCLE, ELLIPSE, polyline or SPLINE" +
                         (skipped.empty() ? std::string() : "; skipped " + skipped));
  }
  drawing.outline = finish_outline(path, std::move(pieces), options, drawing.warnings);
  return drawing;
}

}  // namespace kerf::formats
