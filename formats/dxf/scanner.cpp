#include "formats/dxf/scanner.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "formats/dxf/values.hpp"
#include "formats/input_error.hpp"

namespace kerf::formats::dxf {
namespace {

// dxflib reads lines with fgets into 1024 bytes and would split longer ones.
constexpr size_t kMaxLineLength = 1000;
// Entities, block definitions and table records together (every "0" group). Each costs the
// scan and dxflib a few hundred bytes, so 2·10^6 stays under a gigabyte, far above the drawings
// people cut (tests/formats/limits_test.cpp).
constexpr size_t kMaxRecords = 2'000'000;
// Records are reserved for at most one per this many lines (a LINE of the bench's sheets takes
// 16, AutoCAD's 24), so the records of a drawing are not moved and faulted in again as the
// vector grows (docs/performance.md, Reading). Files with shorter records grow it as before.
constexpr size_t kLinesPerRecordGuess = 12;

class Scanner {
 public:
  Scanner(const std::string& file, const std::string& text) : file_(file), text_(text) {}

  Scan run() {
    if (text_.rfind("AutoCAD Binary DXF", 0) == 0)
      throw InputError(file_, "", "binary DXF is not supported: save the drawing as ASCII DXF");
    if (text_.empty()) throw InputError(file_, "", "the file is empty");
    // A UTF-8 byte order mark before the first group is passed over (pass 2 does too).
    if (text_.rfind("\xEF\xBB\xBF", 0) == 0) pos_ = 3;
    const auto lines = static_cast<size_t>(std::count(text_.begin(), text_.end(), '\n'));
    scan_.records.reserve(std::min(lines / kLinesPerRecordGuess + 1, kMaxRecords));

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
      section_ = section_of(value);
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
    if (counted_ == Counted::LwPolyline) {
      if (code == 90) {
        if (r.n10 > 0) fail_record("vertex count (group 90) after the vertices");
        declare(90);
      } else if (code == 10 || code == 20 || code == 30 || code == 42) {
        need(90, "vertices");
        if (code == 10) ++r.n10;
        if (code == 42 && r.n10 == 0) fail_record("bulge (group 42) before the first vertex");
      }
    } else if (counted_ == Counted::Spline) {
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
    } else if (counted_ == Counted::Leader) {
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
    if (counted_ == Counted::LwPolyline) check(90, r.n10, "vertices");
    if (counted_ == Counted::Spline) {
      check(72, r.n40, "knots");
      check(73, r.n10, "control points");
      if (r.declared.count(74)) check(74, r.n11, "fit points");
      if (r.n41 != 0 && r.n41 != r.n10)
        fail_record("has " + std::to_string(r.n41) + " weights for " + std::to_string(r.n10) +
                    " control points");
    }
    if (counted_ == Counted::Leader) check(76, r.n10, "vertices");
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
    counted_ = type == "LWPOLYLINE" ? Counted::LwPolyline
               : type == "SPLINE"   ? Counted::Spline
               : type == "LEADER"   ? Counted::Leader
                                    : Counted::None;
    Record& r = scan_.records.emplace_back();
    r.type = type;
    r.line = line;
    r.section = section_;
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
  // The current record's type among those with counted arrays, so that each group does not
  // compare the type's name again.
  enum class Counted { None, LwPolyline, Spline, Leader } counted_ = Counted::None;
  std::optional<size_t> block_;
  std::vector<std::pair<size_t, size_t>> block_of_;  // (entity record, BLOCK record)
};

}  // namespace

Scan scan_groups(const std::string& file, const std::string& text) {
  return Scanner(file, text).run();
}

}  // namespace kerf::formats::dxf
