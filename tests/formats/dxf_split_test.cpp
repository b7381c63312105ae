// The DXF reader's dxflib pass on two threads (formats/dxf/collector.hpp): a drawing large
// enough to be split reads exactly as its two halves read one at a time, each too small to be
// split, and the cut passes over the entities that dxflib reads across records.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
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

}  // namespace
}  // namespace kerf::test::dxf
