#include "formats/dxf/collector.hpp"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <cstdint>
#include <future>
#include <initializer_list>
#include <istream>
#include <locale>
#include <optional>
#include <sstream>
#include <streambuf>
#include <system_error>
#include <string_view>

#include "formats/dxf/handed.hpp"
#include "formats/dxf/values.hpp"
#include "formats/input_error.hpp"

namespace kerf::formats::dxf {
namespace {

// Writes the data of records first_record, first_record + 1, ... into `data` (one slot per
// record), as dxflib completes them; another Collector may fill the slots before first_record
// at the same time (collect_entities).
class Collector : public DL_CreationAdapter {
 public:
  Collector(const std::vector<Record>& records, std::vector<Data>& data, size_t first_record)
      : records_(records), data_(data), started_(first_record) {}

  std::optional<int> insunits() const { return insunits_; }
  const std::optional<std::string>& mismatch() const { return mismatch_; }
  size_t groups0() const { return started_; }

  // Called before dxflib reads each group 0 (feed below).
  void group0() { ++started_; }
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
  // dxflib replays the vertices of an earlier LWPOLYLINE for one without a count (group 90):
  // take no more than the vertices pass 1 saw in this one. An empty LWPOLYLINE became a copy
  // of the one before it, and a second pass starting at it (collect_entities) disagreed.
  void addVertex(const DL_VertexData& d) override {
    Data* s = slot({"LWPOLYLINE", "VERTEX"});
    if (!s) return;
    const Vtx v{{d.x, d.y}, d.bulge};
    if (auto* p = std::get_if<PolyE>(s)) {
      if (p->v.size() < records_[last()].n10) p->v.push_back(v);
    } else {
      *s = VertexE{v};
    }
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
      if (r.type == t) return drawn(r) ? &data_[last()] : nullptr;
    if (!mismatch_) mismatch_ = "dxflib and the structure check disagree at " + describe(r);
    return nullptr;
  }
  // Only ENTITIES and BLOCKS are drawn. Elsewhere dxflib is handed no group but 0 (handed.hpp)
  // and may fill a record with what an earlier one left: an LWPOLYLINE in OBJECTS got the last
  // one's vertices, so a read split after that one differed (fuzz_dxf). Nothing is kept.
  static bool drawn(const Record& r) {
    return r.section == Section::Entities || r.section == Section::Blocks;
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
  std::vector<Data>& data_;
  size_t started_;  // group 0s handed to dxflib, counting from record 0
  std::optional<int> insunits_;
  std::optional<std::string> mismatch_;
};

// The file's bytes as dxflib's input stream, without a copy. dxflib only reads through it
// (istream::getline), so the get area may point into the const string.
class TextBuf : public std::streambuf {
 public:
  explicit TextBuf(const std::string& text) {
    char* b = const_cast<char*>(text.data());
    setg(b, b, b + text.size());
  }
  void seek(size_t pos) { setg(eback(), eback() + pos, egptr()); }
  size_t pos() const { return static_cast<size_t>(gptr() - eback()); }
};

size_t line_end(const std::string& text, size_t from) {
  const size_t e = text.find('\n', from);
  return e == std::string::npos ? text.size() : e;
}

// Where one dxflib pass starts and stops: at the file's first group, or at a group 0 (its code
// line at byte `pos`, line `line`) inside `section`; it stops after the group 0 of record
// `stop_record` (which completes the record before it), or at 0/EOF. The collector knows which
// record the pass starts at.
struct Range {
  size_t pos = 0, line = 1;
  Section section = Section::None;
  size_t stop_record = SIZE_MAX;
};

// Hands dxflib the groups pass 1 checked, from the bytes in memory, one group per
// readDxfGroups (which sets the group its handlers read): DL_Dxf::in(file) would read the file
// again through fgets. A UTF-8 byte order mark before the first group is passed over, as
// pass 1 does: dxflib's strtol reads "\xEF\xBB\xBF999" as group 0, so a file that opens with
// a comment disagreed with the structure check. Stops after 0/EOF, as pass 1 does; what
// follows is blank.
void feed(const std::string& file, const std::string& text, const Range& range, DL_Dxf& dxf,
          Collector& collector) {
  // DL_Dxf::in sets the start state (firstCall, no current entity); an empty stream gives it no group.
  std::istringstream none;
  dxf.in(none, &collector);
  TextBuf buf(text);
  std::istream in(&buf);
  Section section = range.section;
  Handed kind = Handed::None;  // of the current record (handed.hpp)
  bool name_next = false;
  size_t pos = range.pos, line = range.line;
  if (pos == 0 && text.rfind("\xEF\xBB\xBF", 0) == 0) pos = 3;
  while (pos < text.size()) {
    const size_t code_end = line_end(text, pos);
    if (code_end == text.size()) break;
    const size_t value_end = line_end(text, code_end + 1);
    const size_t next = std::min(value_end + 1, text.size());
    const int code = static_cast<int>(
        parse_int(trim(std::string_view(text).substr(pos, code_end - pos))).value_or(0));
    std::string_view value = std::string_view(text).substr(code_end + 1, value_end - code_end - 1);
    while (!value.empty() && value.back() == '\r') value.remove_suffix(1);
    if (code == 0) kind = handed_kind(value);
    if (is_handed(section, kind, code)) {
      if (code == 0) collector.group0();
      buf.seek(pos);
      dxf.readDxfGroups(in, &collector);
      if (buf.pos() != next)
        throw InputError(file, "line " + std::to_string(line), "dxflib read this group differently");
      if (code == 0 && collector.groups0() > range.stop_record) break;
    }
    pos = next;
    line += 2;
    if (code == 999) continue;  // a comment between SECTION and its name, as pass 1 allows
    if (name_next && code == 2) section = section_of(value);
    name_next = code == 0 && value == "SECTION";
    if (code == 0 && value == "ENDSEC") section = Section::None;
    if (code == 0 && value == "EOF") break;
  }
}

// dxflib reads numbers with the global C++ locale, which DL_Dxf::in(file) sets to "C" for the
// read; so does this, and puts the caller's back even when dxflib throws. Only when it is not
// "C" already (kerf never changes it): `kerf plan -j 2` reads two drawings at once, and two
// readers swapping the process's one global locale would race.
class ClassicLocale {
 public:
  ClassicLocale() : swapped_(std::locale() != std::locale::classic()) {
    if (swapped_) old_ = std::locale::global(std::locale::classic());
  }
  ~ClassicLocale() {
    if (swapped_) std::locale::global(old_);
  }
  ClassicLocale(const ClassicLocale&) = delete;
  ClassicLocale& operator=(const ClassicLocale&) = delete;

 private:
  bool swapped_;
  std::locale old_;
};

// Entities after which dxflib keeps nothing for the next record: it completes them at the next
// group 0 and clears its values. Not a POLYLINE (its VERTEX and SEQEND records follow), a
// SPLINE (dxflib reuses its arrays when the next one lacks a count group), a HATCH (its loops)
// or a LEADER (its vertices); DL_Dxf has no other state that one entity leaves to the next
// (its file version is not read from the file).
bool self_contained(const std::string& type) {
  for (const char* t : {"LINE", "ARC", "CIRCLE", "ELLIPSE", "LWPOLYLINE", "INSERT", "POINT", "TEXT"})
    if (type == t) return true;
  return false;
}

// The byte at which line `line` (from 1) of `text` starts.
size_t offset_of_line(const std::string& text, size_t line) {
  size_t pos = 0;
  for (size_t l = 1; l < line; ++l) pos = text.find('\n', pos) + 1;
  return pos;
}

}  // namespace

std::optional<size_t> split_record(const Scan& scan, Split split) {
  if (split == Split::Never || scan.model.empty()) return std::nullopt;
  if (split == Split::Allowed && scan.records.size() < kMinRecordsToSplit) return std::nullopt;
  const auto& rs = scan.records;
  for (size_t i = std::max<size_t>(scan.model[scan.model.size() / 2], 1);
       i < rs.size() && rs[i].section == Section::Entities; ++i)
    if (rs[i - 1].section == Section::Entities && self_contained(rs[i - 1].type) &&
        self_contained(rs[i].type))
      return i;
  return std::nullopt;
}

// Two passes, when the drawing is split: the first, on this thread, reads up to the group 0 of
// the cut record (which completes the record before it); the second, on another, from that
// group 0 to the end, with its own DL_Dxf and Collector, into the same data (slots from the
// cut on). Each entity sees the groups it would see in one pass. dxflib's readDxfGroups adds 2
// to a function-static line count that nothing reads; the two passes race on that count only
// (Debian's libdxflib 3.26.4: one `addl` to it, and no other static data written while reading).
Entities collect_entities(const std::string& file, const std::string& text, const Scan& scan,
                          Split split_as) {
  std::vector<Data> data(scan.records.size());
  const std::optional<size_t> planned = split_record(scan, split_as);
  bool split = planned.has_value();
  const size_t cut = planned.value_or(0);
  Collector first(scan.records, data, 0), second(scan.records, data, cut);
  {
    const ClassicLocale classic;
    std::future<void> rest;
    if (split) {
      try {
        rest = std::async(std::launch::async, [&] {
          const size_t line = scan.records[cut].line;
          DL_Dxf dxf;
          feed(file, text, Range{offset_of_line(text, line), line, Section::Entities}, dxf,
               second);
        });
      } catch (const std::system_error&) {
        split = false;  // no thread to be had (--max-memory leaves no room for its stack): one pass
      }
    }
    DL_Dxf dxf;
    // If this throws, rest's destructor waits for the second pass: the error is the first's.
    feed(file, text, Range{0, 1, Section::None, split ? cut : SIZE_MAX}, dxf, first);
    if (rest.valid()) rest.get();
  }
  for (const Collector* c : {&first, &second})
    if (c->mismatch()) throw InputError(file, "", *c->mismatch());
  const bool all_read = split ? first.groups0() > cut && second.groups0() >= scan.records.size()
                              : first.groups0() >= scan.records.size();
  if (!all_read) throw InputError(file, "", "dxflib read fewer entities than the structure check found");
  // dxflib keeps the last $INSUNITS it reads, so a split read keeps the second pass's if it saw
  // one (a header variable past the cut: fuzz_dxf's comparison of one pass with two).
  const std::optional<int> insunits = split && second.insunits() ? second.insunits() : first.insunits();
  return {std::move(data), insunits};
}

}  // namespace kerf::formats::dxf
