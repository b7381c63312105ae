#include "formats/dxf/scanner.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <future>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>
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

// Where a scan starts when it is not the file's start: a group 0 at byte `pos`, on line `line`,
// in the ENTITIES section, with no record open (scan_groups, below).
struct Start {
  size_t pos = 0, line = 1;
};

// What the scan of the file's second part gives: its records and block entries, and the error
// that stopped it, if one did.
struct Part {
  Scan scan;
  std::vector<std::pair<size_t, size_t>> block_of;
  std::exception_ptr error;
  bool cancelled = false;
};

class Scanner {
 public:
  Scanner(const std::string& file, const std::string& text) : file_(file), text_(text) {}

  // The whole file.
  Scan run() {
    start(0);
    groups_until(text_.size());
    finish_file();
    build_containers();
    return std::move(scan_);
  }

  // The first part of a split scan: the file's start up to byte `stop`. True when the scan
  // ended exactly there, between groups, in the state the second part assumed (ENTITIES, no
  // block, no section name due).
  bool run_to(size_t stop) {
    start(0);  // the second part's records are appended: room for all
    groups_until(stop);
    return pos_ == stop && !eof_ && !expect_section_name_ && !block_ &&
           section_ == Section::Entities;
  }

  // After run_to: the records of the second part follow, or (when the second part's guess
  // was wrong) this scan goes on from where it stopped to the end of the file.
  Scan finish(Part part) {
    if (!part.cancelled) return join(std::move(part));
    groups_until(text_.size());
    finish_file();
    build_containers();
    return std::move(scan_);
  }

  // The second part, from `at` to the end, on its own thread; stops early when `cancel` is set.
  Part run_from(Start at, const std::atomic<bool>& cancel) {
    Part part;
    pos_ = at.pos;
    line_ = at.line - 1;
    section_ = Section::Entities;
    first_ = false;
    cancel_ = &cancel;
    try {
      start(at.pos);
      groups_until(text_.size());
      if (!cancel.load(std::memory_order_relaxed)) finish_file();
    } catch (const InputError&) {
      part.error = std::current_exception();
    }
    // A wrong guess: not at a group 0 (the first group was refused before any record).
    part.cancelled = cancel.load(std::memory_order_relaxed) || (part.error && scan_.records.empty());
    part.scan = std::move(scan_);
    part.block_of = std::move(block_of_);
    return part;
  }

 private:
  // The file's own checks when the scan is at its start; reserves the records for the lines
  // from byte `count_from` on.
  void start(size_t count_from) {
    if (pos_ == 0) {
      if (text_.rfind("AutoCAD Binary DXF", 0) == 0)
        throw InputError(file_, "", "binary DXF is not supported: save the drawing as ASCII DXF");
      if (text_.empty()) throw InputError(file_, "", "the file is empty");
      // A UTF-8 byte order mark before the first group is passed over (pass 2 does too).
      if (text_.rfind("\xEF\xBB\xBF", 0) == 0) pos_ = 3;
    }
    const auto lines = static_cast<size_t>(
        std::count(text_.begin() + static_cast<std::ptrdiff_t>(count_from), text_.end(), '\n'));
    scan_.records.reserve(std::min(lines / kLinesPerRecordGuess + 1, kMaxRecords));
  }

  // Reads groups until byte `stop` (a group boundary) or 0/EOF.
  void groups_until(size_t stop) {
    if (eof_) return;
    std::string_view code_line, value_line;
    size_t groups = 0;
    while (pos_ < stop && next_line(code_line)) {
      const size_t line = line_;
      if (!next_line(value_line)) {
        if (trim(code_line).empty()) break;  // a blank last line
        truncated("group code " + quote(trim(code_line)) + " on line " + std::to_string(line) +
                  " has no value");
      }
      const int code = group_code(code_line, line);
      std::string_view value = value_line;
      while (!value.empty() && value.back() == '\r') value.remove_suffix(1);
      if (first_ && code != 999) {
        if (code != 0 || value != "SECTION")
          fail_line(line, "not a DXF file: it must start with group code 0 and SECTION, found " +
                              quote(trim(code_line)) + " and " + quote(value));
        first_ = false;
      }
      pair(code, value, line);
      if (eof_) break;
      if (cancel_ && ++groups % kGroupsPerCancelCheck == 0 && cancel_->load(std::memory_order_relaxed))
        return;
    }
  }

  // The end of the file: 0/EOF came, and nothing but blank lines after it.
  void finish_file() {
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
  }

  // The second part's records after this part's. Its error, if any, is the file's first unless
  // the records together pass kMaxRecords before it, as one scan would have found.
  Scan join(Part part) {
    finish_record();  // the record open at the cut ends at the second part's first group 0
    const size_t offset = scan_.records.size();
    auto& more = part.scan.records;
    if (offset + more.size() > kMaxRecords)
      fail_line(more[kMaxRecords - offset].line,
                "more than " + std::to_string(kMaxRecords) + " entities and table records (kerf's limit)");
    if (part.error) std::rethrow_exception(part.error);
    std::move(more.begin(), more.end(), std::back_inserter(scan_.records));
    for (const auto& [rec, blk] : part.block_of) block_of_.emplace_back(rec + offset, blk + offset);
    scan_.has_entities = scan_.has_entities || part.scan.has_entities;
    scan_.parts = 2;
    build_containers();
    return std::move(scan_);
  }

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

  // How often the second part looks whether it is still wanted.
  static constexpr size_t kGroupsPerCancelCheck = 4096;

  const std::string& file_;
  const std::string& text_;
  size_t pos_ = 0;
  size_t line_ = 0;
  bool first_ = true;  // no group but comments read yet: the next must be 0/SECTION
  const std::atomic<bool>* cancel_ = nullptr;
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

// Files from this size are scanned in two parts, on two threads: below it the thread costs more
// than it saves (a 2 MiB sheet scans in about 10 ms).
constexpr size_t kMinBytesToSplit = size_t{2} << 20;
// How far past the middle a group 0 is looked for.
constexpr size_t kMaxLinesToCut = 1000;

// An entity's name: capitals, digits and underscores (3DFACE), at least one capital (a group
// code after a value "0" is digits only).
bool is_entity_name(std::string_view s) {
  while (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  auto capital = [](char c) { return c >= 'A' && c <= 'Z'; };
  return std::any_of(s.begin(), s.end(), capital) && std::all_of(s.begin(), s.end(), [&](char c) {
           return capital(c) || (c >= '0' && c <= '9') || c == '_';
         });
}

// A guess at a group 0 near the middle of `text`: the first line from there that reads "0"
// (blanks aside) with an entity's name on the next. Only a guess: the line may be a value, or
// outside ENTITIES; the first part's scan finds out.
std::optional<size_t> guess_cut(const std::string& text) {
  const std::string_view t(text);
  size_t pos = t.find('\n', t.size() / 2);
  for (size_t n = 0; pos != std::string_view::npos && n < kMaxLinesToCut; ++n) {
    const size_t line = pos + 1, end = t.find('\n', line);
    if (end == std::string_view::npos) return std::nullopt;
    const size_t next_end = t.find('\n', end + 1);
    if (trim(t.substr(line, end - line)) == "0" && next_end != std::string_view::npos &&
        is_entity_name(t.substr(end + 1, next_end - end - 1)))
      return line;
    pos = end;
  }
  return std::nullopt;
}

}  // namespace

// A large file is scanned in two parts at once. The second starts at a guessed group 0 of the
// ENTITIES section (guess_cut) as if nothing were open there; the first scans up to it and says
// whether that held (Scanner::run_to). If it did, the second part's records follow the first's,
// and its error, if any, is the file's first; if not, the first part scans on alone. Either way
// the records, warnings and errors are those of one scan (DxfSplit tests).
Scan scan_groups(const std::string& file, const std::string& text, Split split) {
  const bool wanted = split == Split::Always || (split == Split::Allowed && text.size() >= kMinBytesToSplit);
  const std::optional<size_t> cut = wanted ? guess_cut(text) : std::nullopt;
  if (!cut) return Scanner(file, text).run();
  std::atomic<bool> cancel{false};
  std::future<Part> rest;
  try {
    rest = std::async(std::launch::async, [&] {
      const auto line = 1 + static_cast<size_t>(std::count(
                                text.begin(), text.begin() + static_cast<std::ptrdiff_t>(*cut), '\n'));
      return Scanner(file, text).run_from(Start{*cut, line}, cancel);
    });
  } catch (const std::system_error&) {
    // No thread to be had (--max-memory leaves no room for its stack): one scan.
    return Scanner(file, text).run();
  }
  // Destroyed first: when the first part throws, the second stops before rest waits for it.
  struct StopRest {
    std::atomic<bool>& flag;
    ~StopRest() { flag.store(true, std::memory_order_relaxed); }
  } stop_rest{cancel};
  Scanner first(file, text);
  if (!first.run_to(*cut)) {
    cancel.store(true, std::memory_order_relaxed);
    rest.wait();
    Part wrong;
    wrong.cancelled = true;
    return first.finish(std::move(wrong));
  }
  return first.finish(rest.get());
}

}  // namespace kerf::formats::dxf
