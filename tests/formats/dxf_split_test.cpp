// The DXF reader's passes on two threads. dxflib's (formats/dxf/collector.hpp): a drawing large
// enough to be split reads exactly as its two halves read one at a time, each too small to be
// split, and the cut passes over the entities that dxflib reads across records. The structure
// scan's (formats/dxf/scanner.hpp): a file scanned in two parts gives the records and the
// error of one scan, and a guess that does not hold falls back to one scan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "formats/dxf/collector.hpp"
#include "formats/dxf/scanner.hpp"
#include "formats/readers.hpp"
#include "tests/formats/dxf_support.hpp"

namespace kerf::test::dxf {
namespace {

using kerf::geometry::Loop;
namespace fd = kerf::formats::dxf;

constexpr double kPi = std::numbers::pi;
constexpr double kCell = 40;  // mm between the shapes: none joins another
constexpr int kColumns = 100;

// Shape i, of kind i % 6, in cell i: an LWPOLYLINE with a bulge, a CIRCLE, three LINEs, an
// ELLIPSE, two ARCs, an INSERT of a square block. Each drawn shape is one loop.
void self_contained_shape(Dxf& dxf, int i) {
  const Point o{(i % kColumns) * kCell, (i / kColumns) * kCell};
  switch (i % 6) {
    case 0: dxf.lwpolyline({{o.x, o.y, 0}, {o.x + 20, o.y, 0.5}, {o.x + 20, o.y + 20, 0}}, true); break;
    case 1: dxf.circle({o.x + 10, o.y + 10}, 7.5); break;
    case 2: dxf.line(o, {o.x + 25, o.y}).line({o.x + 25, o.y}, {o.x, o.y + 15}).line({o.x, o.y + 15}, o); break;
    case 3:
      dxf.entity("ELLIPSE").xy(10, {o.x + 15, o.y + 10}).xy(11, {12, 0}).g(40, 0.5).g(41, 0.0).g(42, 2 * kPi);
      break;
    case 4: dxf.arc({o.x + 10, o.y + 10}, 9, 0, 180).arc({o.x + 10, o.y + 10}, 9, 180, 360); break;
    default: dxf.insert("SQ", o); break;
  }
}

// Entities dxflib reads across records, or whose arrays the next one could reuse: a POLYLINE
// with its VERTEX and SEQEND records, and a quadratic SPLINE closed by one LINE. A run of
// them has no two self-contained records in a row, so no cut inside it.
void carried_shape(Dxf& dxf, int i) {
  const Point o{(i % kColumns) * kCell, (i / kColumns) * kCell};
  if (i % 2 == 0) {
    dxf.polyline({{o.x, o.y, 0}, {o.x + 18, o.y, 0}, {o.x + 18, o.y + 12, 1}, {o.x, o.y + 12, 0}}, true);
    return;
  }
  dxf.entity("SPLINE").g(70, 8).g(71, 2).g(72, 6).g(73, 3).g(74, 0);
  for (double k : {0, 0, 0, 1, 1, 1}) dxf.g(40, k);
  for (Point p : {o, Point{o.x + 10, o.y + 20}, Point{o.x + 20, o.y}}) dxf.xy(10, p).g(30, 0.0);
  dxf.line({o.x + 20, o.y}, o);
}

// Shapes first .. last - 1: carried ones from `carried_from` on, the rest self-contained.
std::string drawing(int first, int last, int carried_from, int carried_to) {
  Dxf dxf;
  dxf.begin_block("SQ").square(0, 0, 16).end_block();
  for (int i = first; i < last; ++i) {
    if (i >= carried_from && i < carried_to) carried_shape(dxf, i);
    else self_contained_shape(dxf, i);
  }
  return dxf.text();
}

bool same_points(const Loop& a, const Loop& b) { return a.points == b.points; }

// By the first point: the loops of both reads in one order.
void sort_loops(std::vector<Loop>& loops) {
  std::sort(loops.begin(), loops.end(), [](const Loop& a, const Loop& b) {
    return std::pair{a.points.front().x, a.points.front().y} < std::pair{b.points.front().x, b.points.front().y};
  });
}

TEST(DxfSplit, ADrawingReadOnTwoThreadsIsItsHalvesReadAlone) {
  // 8000 shapes, ~13 500 records, with a run of 600 carried shapes around the middle of model
  // space; halves of ~8000 and ~5400 records.
  constexpr int kShapes = 8000, kMiddle = 4000, kRun = 300, kHalf = 4400;
  TempDir dir;
  const std::string text = drawing(0, kShapes, kMiddle - kRun, kMiddle + kRun);
  const std::string whole = dir.write("whole.dxf", text);
  const fd::Scan scan = fd::scan_groups(whole, text);
  ASSERT_GE(scan.records.size(), fd::kMinRecordsToSplit);
  const std::optional<size_t> cut = fd::split_record(scan);
  ASSERT_TRUE(cut.has_value());
  // The middle fell in the carried run and the cut passed over what was left of it.
  bool passed_over = false;
  for (size_t r = scan.model[scan.model.size() / 2]; r < *cut; ++r)
    passed_over |= scan.records[r].type == "SEQEND" || scan.records[r].type == "SPLINE";
  EXPECT_TRUE(passed_over);

  // The halves, each too small to be split.
  const std::string first_text = drawing(0, kHalf, kMiddle - kRun, kMiddle + kRun);
  const std::string second_text = drawing(kHalf, kShapes, kMiddle - kRun, kMiddle + kRun);
  const std::string first = dir.write("first.dxf", first_text);
  const std::string second = dir.write("second.dxf", second_text);
  EXPECT_FALSE(fd::split_record(fd::scan_groups(first, first_text)));
  EXPECT_FALSE(fd::split_record(fd::scan_groups(second, second_text)));

  std::vector<Loop> split = read_dxf(whole, {}).outline.loops;
  ASSERT_EQ(split.size(), static_cast<size_t>(kShapes));
  std::vector<Loop> halves = read_dxf(first, {}).outline.loops;
  for (Loop& l : read_dxf(second, {}).outline.loops) halves.push_back(std::move(l));
  sort_loops(split);
  sort_loops(halves);
  ASSERT_EQ(halves.size(), split.size());
  for (size_t i = 0; i < split.size(); ++i)
    ASSERT_TRUE(same_points(split[i], halves[i])) << "loop " << i << ": " << split[i].origin;
}

// dxflib keeps the last $INSUNITS it reads: one in a second HEADER past the cut is the split
// read's too. One in OBJECTS (fuzz_dxf made one by copying a piece of the header there) is not
// handed to dxflib at all (handed.hpp): the HEADER's counts, either way.
TEST(DxfSplit, AnInsunitsPastTheCutIsKeptAsInOnePass) {
  Dxf dxf(4);
  for (int i = 0; i < 600; ++i) self_contained_shape(dxf, i);
  const std::string text = dxf.text();
  const size_t end = text.rfind("0\nEOF\n");
  for (const auto& [section, want] : {std::pair{"HEADER", 1}, std::pair{"OBJECTS", 4}}) {
    SCOPED_TRACE(section);
    std::string late = text;
    late.replace(end, 6, std::string("0\nSECTION\n2\n") + section + "\n9\n$INSUNITS\n70\n1\n0\nENDSEC\n0\nEOF\n");
    const fd::Scan scan = fd::scan_groups("late.dxf", late, fd::Split::Never);
    ASSERT_TRUE(fd::split_record(scan, fd::Split::Always).has_value());
    const fd::Entities one = fd::collect_entities("late.dxf", late, scan, fd::Split::Never);
    const fd::Entities two = fd::collect_entities("late.dxf", late, scan, fd::Split::Always);
    EXPECT_EQ(one.insunits, std::optional<int>(want));
    EXPECT_EQ(two.insunits, one.insunits);
    EXPECT_TRUE(two.data == one.data);
  }
}

// A section kerf does not read gets only its group 0s handed to dxflib, and keeps no entity
// data (handed.hpp, collector.cpp). Pass 1 checks no number there, and dxflib read this
// CIRCLE's empty radius into a double it never set, so two reads of the file differed; an
// LWPOLYLINE in OBJECTS got the vertices of the last one dxflib had read, so a read split after
// that one differed (both fuzz_dxf).
TEST(DxfSplit, ASectionKerfDoesNotReadKeepsNoData) {
  const std::string other =
      "999\nkerf plan {file}\n0\nSECTION\n2\nENTETIIS\n0\nCIRCLE\n10\n5\n20\n5\n40\n\n5\n4M\n0\nENDSEC\n0\nEOF\n";
  const fd::Scan scan = fd::scan_groups("other.dxf", other, fd::Split::Never);
  ASSERT_EQ(scan.records.size(), 4u);  // SECTION, CIRCLE, ENDSEC, EOF
  EXPECT_TRUE(std::holds_alternative<std::monostate>(
      fd::collect_entities("other.dxf", other, scan, fd::Split::Never).data.at(1)));

  Dxf dxf;
  for (int i = 0; i < 600; ++i) self_contained_shape(dxf, i);
  std::string text = dxf.text();
  text.replace(text.rfind("0\nEOF\n"), 6,
               "0\nSECTION\n2\nOBJECTS\n0\nLWPOLYLINE\n90\n2\n10\n0\n20\n0\n10\n5\n20\n5\n0\nENDSEC\n0\nEOF\n");
  const fd::Scan s = fd::scan_groups("objects.dxf", text, fd::Split::Never);
  const fd::Entities one = fd::collect_entities("objects.dxf", text, s, fd::Split::Never);
  const fd::Entities two = fd::collect_entities("objects.dxf", text, s, fd::Split::Always);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(one.data.at(s.records.size() - 3)));
  EXPECT_TRUE(two.data == one.data);
}

// --- the structure scan in two parts --------------------------------------------------------

void expect_same_scan(const fd::Scan& a, const fd::Scan& b) {
  ASSERT_EQ(a.records.size(), b.records.size());
  for (size_t i = 0; i < a.records.size(); ++i) {
    const fd::Record &x = a.records[i], &y = b.records[i];
    ASSERT_TRUE(x.type == y.type && x.line == y.line && x.section == y.section &&
                x.handle == y.handle && x.layer == y.layer && x.name == y.name &&
                x.flags == y.flags && x.colour == y.colour && x.paper_space == y.paper_space &&
                x.declared == y.declared && x.n10 == y.n10 && x.n11 == y.n11 && x.n40 == y.n40 &&
                x.n41 == y.n41)
        << "record " << i << ": " << fd::describe(x) << " / " << fd::describe(y);
  }
  EXPECT_EQ(a.model, b.model);
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  for (const auto& [name, block] : a.blocks) {
    ASSERT_TRUE(b.blocks.count(name)) << name;
    EXPECT_EQ(block.record, b.blocks.at(name).record);
    EXPECT_EQ(block.entities, b.blocks.at(name).entities);
  }
  EXPECT_EQ(a.has_entities, b.has_entities);
  EXPECT_EQ(a.layers, b.layers);
  EXPECT_EQ(a.hidden_layers, b.hidden_layers);
}

// The message of the InputError that scanning `text` throws, or "" when it throws none.
std::string scan_error(const std::string& text, fd::Split split) {
  try {
    fd::scan_groups("big.dxf", text, split);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

// A drawing of some 3 MB (past the 2 MiB from which the scan is split), with a header, hidden
// layers and a block.
std::string big_drawing() {
  Dxf dxf;
  dxf.layer("HIDDEN", 1, 7).layer("OFF", 0, -3);
  dxf.begin_block("SQ").square(0, 0, 16).end_block();
  for (int i = 0; i < 36000; ++i) {
    if (i % 97 == 0) dxf.circle({i * 1.0, 0}, 3, i % 2 ? "HIDDEN" : "OFF");
    if (i % 50 == 25) carried_shape(dxf, i);
    else self_contained_shape(dxf, i);
  }
  return dxf.text();
}

TEST(DxfSplitScan, ALargeFileScannedInTwoPartsIsOneScan) {
  const std::string text = big_drawing();
  ASSERT_GE(text.size(), size_t{3} << 20);
  const fd::Scan split = fd::scan_groups("big.dxf", text, fd::Split::Allowed);
  EXPECT_EQ(split.parts, 2);
  const fd::Scan one = fd::scan_groups("big.dxf", text, fd::Split::Never);
  EXPECT_EQ(one.parts, 1);
  expect_same_scan(split, one);
}

// Replaces the `nth` "\n10\n" group's value after byte `from` with `value`.
std::string with_value(std::string text, size_t from, const std::string& value) {
  const size_t code = text.find("\n10\n", from);
  const size_t begin = code + 4, end = text.find('\n', begin);
  return text.replace(begin, end - begin, value);
}

TEST(DxfSplitScan, ErrorsAreThoseOfOneScan) {
  const std::string text = big_drawing();
  const size_t n = text.size();
  std::vector<std::pair<std::string, std::string>> cases = {
      {"a bad number in the second part", with_value(text, n * 3 / 4, "1.5e")},
      {"bad numbers in both parts", with_value(with_value(text, n * 3 / 4, "x"), n / 4, "nan")},
      {"a bad number just after the middle", with_value(text, n / 2, "--1")},
      {"no 0/EOF", text.substr(0, n - 4)},
      {"data after 0/EOF", text + "0\nLINE\n"},
      {"a group code that is not one, in the second part", text.substr(0, n * 2 / 3) + "\nX" + text.substr(n * 2 / 3)},
  };
  for (const auto& [what, bad] : cases) {
    SCOPED_TRACE(what);
    const std::string one = scan_error(bad, fd::Split::Never);
    EXPECT_FALSE(one.empty());
    EXPECT_EQ(scan_error(bad, fd::Split::Allowed), one);
  }
}

TEST(DxfSplitScan, ARecordOpenAtTheCutIsCheckedAsInOneScan) {
  // An LWPOLYLINE of 200 vertices that declares 201, with the file's middle inside it: the
  // cut is the group 0 after it (within the lines guess_cut looks at), and its count is checked
  // when the parts are joined.
  Dxf half;
  for (int i = 0; i < 12000; ++i) self_contained_shape(half, i);
  std::vector<std::tuple<double, double, double>> v;
  for (int i = 0; i < 200; ++i) v.emplace_back(i, (i % 2) * 5.0, 0);
  Dxf bad;
  bad.lwpolyline(v, true);
  std::string poly = bad.text();
  poly = poly.substr(poly.find("0\nLWPOLYLINE"));
  poly = poly.substr(0, poly.find("0\nENDSEC"));
  const std::string count = "\n90\n200\n";
  poly.replace(poly.find(count), count.size(), "\n90\n201\n");
  std::string entities = half.text();
  const std::string open = "0\nSECTION\n2\nENTITIES\n";
  const size_t body = entities.find(open) + open.size();
  const std::string shapes = entities.substr(body, entities.find("0\nENDSEC\n0\nEOF") - body);
  const std::string text = entities.substr(0, body) + shapes + poly + shapes + "0\nENDSEC\n0\nEOF\n";
  const std::string one = scan_error(text, fd::Split::Never);
  EXPECT_NE(one.find("declares 201 vertices (group 90) but has 200"), std::string::npos)
      << one << " / " << text.size();
  EXPECT_EQ(scan_error(text, fd::Split::Allowed), one);
}

TEST(DxfSplitScan, PastTwoMillionRecordsTheLimitNamesTheSameLine) {
  std::string text = "  0\nSECTION\n  2\nENTITIES\n";
  for (int i = 0; i < 2'000'001; ++i) text += "  0\nPOINT\n";
  text += "  0\nENDSEC\n  0\nEOF\n";
  const std::string one = scan_error(text, fd::Split::Never);
  EXPECT_NE(one.find("more than 2000000 entities and table records"), std::string::npos) << one;
  EXPECT_EQ(scan_error(text, fd::Split::Allowed), one);
}

TEST(DxfSplitScan, AGuessOutsideTheEntitiesSectionFallsBackToOneScan) {
  // The middle of the file is in the BLOCKS section: a block of 20 000 entities, inserted once.
  Dxf dxf;
  dxf.begin_block("BIG");
  for (int i = 0; i < 26000; ++i) self_contained_shape(dxf, i % 6 == 5 ? i + 1 : i);
  dxf.end_block();
  dxf.insert("BIG", {0, 0});
  const std::string text = dxf.text();
  ASSERT_GE(text.size(), size_t{2} << 20);
  const fd::Scan split = fd::scan_groups("big.dxf", text, fd::Split::Allowed);
  EXPECT_EQ(split.parts, 1);
  expect_same_scan(split, fd::scan_groups("big.dxf", text, fd::Split::Never));
}

}  // namespace
}  // namespace kerf::test::dxf
