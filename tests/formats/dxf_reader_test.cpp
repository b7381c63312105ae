// DXF reader: golden summaries of the samples (counts, lengths, areas, boxes against
// analytic values), invariance to entity order and direction, units, layers, block
// references and warnings. Bad input: dxf_bad_input_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <locale>
#include <numbers>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "formats/readers.hpp"
#include "geometry/ring.hpp"
#include "tests/formats/dxf_support.hpp"
#include "tests/support/tolerances.hpp"

// In the support's namespace: its writer, paths and error_of, and the reader's names.
namespace kerf::test::dxf {
namespace {

using kerf::geometry::BBox;
using kerf::geometry::Loop;
namespace t = kerf::test;

constexpr double kPi = std::numbers::pi;

double length(const Loop& l) { return kerf::geometry::perimeter(l.points); }
double area(const Loop& l) { return std::abs(kerf::geometry::signed_area(l.points)); }
BBox box(const Loop& l) { return kerf::geometry::bounding_box(l.points); }

void expect_box(const BBox& b, double x0, double y0, double x1, double y1) {
  EXPECT_NEAR(b.xmin, x0, t::kBBoxMm);
  EXPECT_NEAR(b.ymin, y0, t::kBBoxMm);
  EXPECT_NEAR(b.xmax, x1, t::kBBoxMm);
  EXPECT_NEAR(b.ymax, y1, t::kBBoxMm);
}

void expect_loop(const Loop& l, double a, double len, double x0, double y0, double x1, double y1) {
  SCOPED_TRACE(l.origin);
  EXPECT_NEAR(area(l), a, std::max(a * t::kAreaRelative, t::kChordAreaPerLength * len));
  EXPECT_NEAR(length(l), len, len * t::kLengthRelative);
  expect_box(box(l), x0, y0, x1, y1);
}

// The loop whose bounding box centre is nearest to (x, y).
const Loop& loop_near(const Drawing& d, double x, double y) {
  const Loop* best = nullptr;
  double best_d = 1e300;
  for (const Loop& l : d.outline.loops) {
    const BBox b = box(l);
    const double dd = std::hypot(0.5 * (b.xmin + b.xmax) - x, 0.5 * (b.ymin + b.ymax) - y);
    if (dd < best_d) best_d = dd, best = &l;
  }
  return *best;
}

// ---------------------------------------------------------------------------------
// Samples.

TEST(DxfSamples, Square) {
  const Drawing d = read_dxf(sample("square.dxf"), {});
  EXPECT_EQ(d.format, "dxf");
  EXPECT_EQ(d.units, "mm ($INSUNITS 4)");
  EXPECT_DOUBLE_EQ(d.mm_per_unit, 1.0);
  EXPECT_TRUE(d.warnings.empty());
  ASSERT_EQ(d.outline.loops.size(), 1u);
  ASSERT_EQ(d.outline.parts.size(), 1u);
  const Loop& l = d.outline.loops[0];
  EXPECT_FALSE(l.is_hole());
  EXPECT_NEAR(area(l), 360000.0, 360000.0 * t::kTightRelative);
  EXPECT_NEAR(length(l), 2400.0, 2400.0 * t::kTightRelative);
  expect_box(box(l), 0, 0, 600, 600);
  EXPECT_GT(kerf::geometry::signed_area(l.points), 0);  // outer boundary counter-clockwise
  EXPECT_NE(l.origin.find("LINE handle"), std::string::npos) << l.origin;
  EXPECT_NE(l.origin.find("on layer CUT"), std::string::npos) << l.origin;
}

TEST(DxfSamples, RoundedCut) {
  const Drawing d = read_dxf(sample("rounded_cut.dxf"), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  // Square less the notch: 120 x 190 mm of walls and a half disc of radius 60.
  const double a = 600.0 * 600.0 - 120.0 * 190.0 - kPi * 60 * 60 / 2;
  const double len = 4 * 600.0 - 120.0 + 2 * 190.0 + kPi * 60;
  expect_loop(d.outline.loops[0], a, len, 0, 0, 600, 600);
  // The bottom of the notch's arc is at y = 250 in the middle of the side.
  double top = 0;
  for (Point p : d.outline.loops[0].points)
    if (p.x > 240 && p.x < 360 && p.y < 300) top = std::max(top, p.y);
  EXPECT_NEAR(top, 250, t::kBBoxMm);
}

TEST(DxfSamples, CardioidKeepsItsCusp) {
  const double a = 300.0;
  const Drawing d = read_dxf(sample("cardioid.dxf"), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  const Loop& l = d.outline.loops[0];
  const double ymax = 1.5 * std::sqrt(3.0) * a;
  expect_loop(l, 6 * kPi * a * a, 16 * a, -3 * a, -ymax, 1.5 * a, ymax);
  // The cusp at (a, 0) is a vertex where the path turns back on itself.
  const auto& p = l.points;
  size_t k = 0;
  for (size_t i = 1; i < p.size(); ++i)
    if (std::hypot(p[i].x - a, p[i].y) < std::hypot(p[k].x - a, p[k].y)) k = i;
  EXPECT_LT(std::hypot(p[k].x - a, p[k].y), t::kBBoxMm);
  const Point in = p[k] - p[(k + p.size() - 1) % p.size()];
  const Point out = p[(k + 1) % p.size()] - p[k];
  const double turn = std::acos(kerf::geometry::dot(in, out) /
                                (kerf::geometry::norm(in) * kerf::geometry::norm(out)));
  EXPECT_GT(turn, 170.0 * kPi / 180.0);
}

TEST(DxfSamples, PlateWithHoles) {
  const Drawing d = read_dxf(sample("plate_holes.dxf"), {});
  ASSERT_EQ(d.outline.loops.size(), 5u);
  ASSERT_EQ(d.outline.parts.size(), 1u);
  EXPECT_EQ(d.outline.parts[0].holes.size(), 4u);
  const double r = 40;
  const Loop& outer = d.outline.loops[d.outline.parts[0].outer];
  expect_loop(outer, 800.0 * 500.0 - (4 - kPi) * r * r, 2 * (800.0 + 500.0) - 8 * r + 2 * kPi * r,
              0, 0, 800, 500);

  const Loop& c60 = loop_near(d, 150, 250);
  EXPECT_TRUE(c60.is_hole());
  expect_loop(c60, kPi * 60 * 60, 2 * kPi * 60, 90, 190, 210, 310);
  const Loop& c40 = loop_near(d, 650, 380);
  EXPECT_TRUE(c40.is_hole());
  expect_loop(c40, kPi * 40 * 40, 2 * kPi * 40, 610, 340, 690, 420);

  // Ellipse: semi-axes 100 and 50, major axis at 30 degrees; perimeter 4 a E(e).
  const Loop& el = loop_near(d, 400, 330);
  EXPECT_TRUE(el.is_hole());
  const double ea = 100, eb = 50, th = kPi / 6;
  const double hx = std::sqrt(ea * ea * std::cos(th) * std::cos(th) + eb * eb * std::sin(th) * std::sin(th));
  const double hy = std::sqrt(ea * ea * std::sin(th) * std::sin(th) + eb * eb * std::cos(th) * std::cos(th));
  expect_loop(el, kPi * ea * eb, 4 * ea * std::comp_ellint_2(std::sqrt(1 - (eb * eb) / (ea * ea))),
              400 - hx, 330 - hy, 400 + hx, 330 + hy);

  // Slot of two loose LINEs and two ARCs.
  const Loop& slot = loop_near(d, 400, 120);
  EXPECT_TRUE(slot.is_hole());
  expect_loop(slot, 200.0 * 60 + kPi * 30 * 30, 400 + 2 * kPi * 30, 270, 90, 530, 150);
  for (int h : d.outline.parts[0].holes)
    EXPECT_LT(kerf::geometry::signed_area(d.outline.loops[h].points), 0);  // holes clockwise
}

// The bracket of sheet_inches.dxf in block coordinates (inches), base point (2, 1).
struct Placement {
  Point at;
  double rot_deg, sx, sy;
};

Point place(const Placement& pl, Point p) {
  const double c = std::cos(pl.rot_deg * kPi / 180), s = std::sin(pl.rot_deg * kPi / 180);
  const Point q{pl.sx * (p.x - 2.0), pl.sy * (p.y - 1.0)};
  return {25.4 * (pl.at.x + c * q.x - s * q.y), 25.4 * (pl.at.y + s * q.x + c * q.y)};
}

TEST(DxfSamples, SheetInInchesWithBlocks) {
  const Drawing d = read_dxf(sample("sheet_inches.dxf"), only({"CUT"}));
  EXPECT_EQ(d.units, "in ($INSUNITS 1)");
  EXPECT_DOUBLE_EQ(d.mm_per_unit, 25.4);
  ASSERT_EQ(d.outline.loops.size(), 8u);
  ASSERT_EQ(d.outline.parts.size(), 4u);

  // Three direct inserts and one through block NESTED (at (12, 14), BRACKET mirrored).
  const std::vector<Placement> brackets{{{2, 1}, 0, 1, 1},
                                        {{20, 3}, 90, 1, 1},
                                        {{28, 2}, 30, 0.5, 0.5},
                                        {{12, 14}, 0, -1, 1}};
  const double in2 = 25.4 * 25.4;
  for (const Placement& pl : brackets) {
    SCOPED_TRACE(pl.at.x);
    const double s = std::abs(pl.sy);
    BBox want;
    for (Point v : {Point{0, 0}, Point{10, 0}, Point{10, 3}, Point{3, 8}, Point{0, 8}})
      want.add(place(pl, v));
    const Loop& outer = loop_near(d, 0.5 * (want.xmin + want.xmax), 0.5 * (want.ymin + want.ymax));
    EXPECT_FALSE(outer.is_hole());
    // L-shape 45 in^2 plus the concave fillet's 1 - pi/4; perimeter 34 + pi/2 in.
    expect_loop(outer, (46 - kPi / 4) * s * s * in2, (34 + kPi / 2) * s * 25.4, want.xmin,
                want.ymin, want.xmax, want.ymax);
    const Point c = place(pl, {1.5, 1.5});
    const double r = 0.75 * s * 25.4;
    const Loop& hole = loop_near(d, c.x, c.y);
    EXPECT_TRUE(hole.is_hole());
    EXPECT_EQ(hole.parent, static_cast<int>(&outer - d.outline.loops.data()));
    expect_loop(hole, kPi * r * r, 2 * kPi * r, c.x - r, c.y - r, c.x + r, c.y + r);
  }
  // Entities on layer 0 inside the blocks took the INSERT's layer CUT.
  EXPECT_NE(d.outline.loops[0].origin.find("on layer CUT, in block BRACKET"), std::string::npos)
      << d.outline.loops[0].origin;

  // Unsupported entities are warnings, one per type, with the count and handles.
  for (const char* type : {"TEXT", "POINT", "DIMENSION"}) {
    EXPECT_TRUE(has_warning(d, std::string("skipped 1 ") + type + " entity (handle "))
        << type;
  }
  EXPECT_TRUE(has_warning(d, "layer filter skipped 2 entities on NOTES"));
}

TEST(DxfSamples, SheetStrayLineWithoutFilterIsAnOpenChain) {
  const std::string path = sample("sheet_inches.dxf");
  const std::string msg = error_of(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("open chain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("on layer NOTES"), std::string::npos) << msg;
  // The stray line runs from (0, 20) to (15, 22) inches.
  EXPECT_NE(msg.find("(0, 508) mm"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(381, 558.8) mm"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------------
// Order and direction do not matter.

TEST(DxfOrder, SquareInEveryOrderAndDirection) {
  TempDir dir;
  const std::vector<std::pair<Point, Point>> sides{
      {{0, 0}, {600, 0}}, {{600, 0}, {600, 600}}, {{600, 600}, {0, 600}}, {{0, 600}, {0, 0}}};
  std::vector<int> order{0, 1, 2, 3};
  int variant = 0;
  do {
    for (int flips = 0; flips < 16; flips += 5) {
      Dxf dxf;
      for (int k : order) {
        auto [a, b] = sides[k];
        if (flips & (1 << k)) std::swap(a, b);
        dxf.line(a, b);
      }
      const std::string path = dir.write(file_name("sq", variant++), dxf.text());
      const Drawing d = read_dxf(path, {});
      ASSERT_EQ(d.outline.loops.size(), 1u) << path;
      EXPECT_NEAR(area(d.outline.loops[0]), 360000.0, 1e-6) << path;
      EXPECT_NEAR(length(d.outline.loops[0]), 2400.0, 1e-9) << path;
      EXPECT_GT(kerf::geometry::signed_area(d.outline.loops[0].points), 0) << path;
    }
  } while (std::next_permutation(order.begin(), order.end()));
}

TEST(DxfOrder, PolylineDirectionAndOldStylePolyline) {
  TempDir dir;
  // The rounded cut drawn clockwise (bulges change sign) and as a POLYLINE with VERTEXes.
  std::vector<std::tuple<double, double, double>> ccw{{0, 0, 0},    {240, 0, 0},  {240, 190, -1},
                                                       {360, 190, 0}, {360, 0, 0}, {600, 0, 0},
                                                       {600, 600, 0}, {0, 600, 0}};
  std::vector<std::tuple<double, double, double>> cw;
  for (size_t i = ccw.size(); i-- > 0;) {
    // Reversed, each segment's bulge moves to its other end and changes sign.
    const double b = -std::get<2>(ccw[(i + ccw.size() - 1) % ccw.size()]);
    cw.push_back({std::get<0>(ccw[i]), std::get<1>(ccw[i]), b});
  }
  const double a = 600.0 * 600.0 - 120.0 * 190.0 - kPi * 60 * 60 / 2;
  const double len = 4 * 600.0 - 120.0 + 2 * 190.0 + kPi * 60;
  for (int v = 0; v < 3; ++v) {
    Dxf dxf;
    if (v == 0) dxf.lwpolyline(cw, true);
    if (v == 1) dxf.polyline(ccw, true);
    if (v == 2) dxf.polyline(cw, true);
    const Drawing d = read_dxf(dir.write(file_name("rc", v), dxf.text()), {});
    ASSERT_EQ(d.outline.loops.size(), 1u);
    expect_loop(d.outline.loops[0], a, len, 0, 0, 600, 600);
  }
}

TEST(DxfOrder, SlotFromShuffledLinesAndArcs) {
  TempDir dir;
  Dxf dxf;
  dxf.line({500, 150}, {300, 150}).arc({300, 120}, 30, 90, 270).arc({500, 120}, 30, 270, 450);
  dxf.line({500, 90}, {300, 90});
  const Drawing d = read_dxf(dir.write("slot.dxf", dxf.text()), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  expect_loop(d.outline.loops[0], 200.0 * 60 + kPi * 900, 400 + 60 * kPi, 270, 90, 530, 150);
}

// ---------------------------------------------------------------------------------
// Units and tolerances.

TEST(DxfUnits, InsunitsCodesConvertToMm) {
  TempDir dir;
  const std::vector<std::tuple<int, double, std::string>> codes{
      {1, 25.4, "in"},  {2, 304.8, "ft"}, {4, 1.0, "mm"},      {5, 10.0, "cm"},
      {6, 1000.0, "m"}, {9, 0.0254, "mil"}, {10, 914.4, "yd"}, {14, 100.0, "dm"},
      {21, 1200.0 / 3937.0 * 1000.0, "US survey ft"}};
  for (const auto& [code, mm, name] : codes) {
    SCOPED_TRACE(code);
    Dxf dxf(code);
    dxf.square(0, 0, 10);
    const Drawing d = read_dxf(dir.write(file_name("u", code), dxf.text()), {});
    EXPECT_EQ(d.units, name + " ($INSUNITS " + std::to_string(code) + ")");
    EXPECT_DOUBLE_EQ(d.mm_per_unit, mm);
    EXPECT_NEAR(area(d.outline.loops[0]), 100 * mm * mm, 100 * mm * mm * t::kTightRelative);
    EXPECT_TRUE(d.warnings.empty());
  }
}

TEST(DxfUnits, UnitlessOrMissingInsunitsAssumesMmOrTheOption) {
  TempDir dir;
  const std::string zero = dir.write("zero.dxf", Dxf(0).square(0, 0, 10).text());
  const std::string none = dir.write("none.dxf", Dxf(std::nullopt).square(0, 0, 10).text());
  const std::string odd = dir.write("odd.dxf", Dxf(99).square(0, 0, 10).text());

  Drawing d = read_dxf(zero, {});
  EXPECT_EQ(d.units, "mm (assumed: $INSUNITS 0, unitless)");
  EXPECT_DOUBLE_EQ(d.mm_per_unit, 1.0);
  EXPECT_TRUE(has_warning(d, "assumed mm"));

  d = read_dxf(none, {});
  EXPECT_EQ(d.units, "mm (assumed: no $INSUNITS)");
  EXPECT_TRUE(has_warning(d, "no $INSUNITS"));

  d = read_dxf(odd, {});
  EXPECT_TRUE(has_warning(d, "unknown $INSUNITS 99"));

  ReadOptions in;
  in.units = "in";
  d = read_dxf(zero, in);
  EXPECT_DOUBLE_EQ(d.mm_per_unit, 25.4);
  EXPECT_EQ(d.units, "in (from the options; $INSUNITS 0, unitless)");
  EXPECT_NEAR(area(d.outline.loops[0]), 100 * 645.16, 1e-6);

  // A drawing with units keeps them; the option is noted as ignored.
  d = read_dxf(sample("square.dxf"), in);
  EXPECT_DOUBLE_EQ(d.mm_per_unit, 1.0);
  EXPECT_TRUE(has_warning(d, "ignored"));

  ReadOptions nonsense;
  nonsense.units = "furlong";
  const std::string msg = error_of(zero, nonsense);
  EXPECT_NE(msg.find("unknown unit 'furlong'"), std::string::npos) << msg;
}

TEST(DxfUnits, ChordToleranceIsInMillimetres) {
  TempDir dir;
  // The same 19.05 mm circle in inches and in mm flattens to the same vertices.
  const Drawing in = read_dxf(dir.write("in.dxf", Dxf(1).circle({0, 0}, 0.75).text()), {});
  const Drawing mm = read_dxf(dir.write("mm.dxf", Dxf(4).circle({0, 0}, 19.05).text()), {});
  EXPECT_EQ(in.outline.loops[0].points.size(), mm.outline.loops[0].points.size());
  // As many chords as a 0.01 mm sagitta allows on a 19.05 mm radius.
  const double step = 2 * std::acos(1 - 0.01 / 19.05);
  EXPECT_EQ(in.outline.loops[0].points.size(), static_cast<size_t>(std::ceil(2 * kPi / step)));

  ReadOptions coarse;
  coarse.tol.chord = 1.0;
  const Drawing fine = read_dxf(sample("cardioid.dxf"), {});
  const Drawing rough = read_dxf(sample("cardioid.dxf"), coarse);
  EXPECT_LT(rough.outline.loops[0].points.size(), fine.outline.loops[0].points.size());
  // Chords cut inside the curve by at most the tolerance times the perimeter.
  EXPECT_NEAR(area(rough.outline.loops[0]), 6 * kPi * 300 * 300, 4800 * coarse.tol.chord);
}

// ---------------------------------------------------------------------------------
// Entities.

TEST(DxfEntities, RationalSplineQuarterCircle) {
  TempDir dir;
  Dxf dxf;
  const double r = 200, w = std::sqrt(0.5);
  dxf.entity("SPLINE").g(70, 8 + 4).g(71, 2).g(72, 6).g(73, 3).g(74, 0);
  for (double k : {0, 0, 0, 1, 1, 1}) dxf.g(40, k);
  for (auto [p, wt] : {std::pair{Point{r, 0}, 1.0}, {Point{r, r}, w}, {Point{0, r}, 1.0}})
    dxf.xy(10, p).g(30, 0.0).g(41, wt);
  dxf.line({0, 0}, {r, 0}).line({0, r}, {0, 0});
  const Drawing d = read_dxf(dir.write("q.dxf", dxf.text()), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  expect_loop(d.outline.loops[0], kPi * r * r / 4, 2 * r + kPi * r / 2, 0, 0, r, r);
}

TEST(DxfEntities, FitPointSplines) {
  TempDir dir;
  const double r = 200;
  // Closed (periodic) spline through 36 points of a circle.
  Dxf closed;
  closed.entity("SPLINE").g(70, 1 + 8).g(71, 3).g(72, 0).g(73, 0).g(74, 36);
  for (int k = 0; k < 36; ++k)
    closed.xy(11, {r * std::cos(k * kPi / 18), r * std::sin(k * kPi / 18)}).g(31, 0.0);
  Drawing d = read_dxf(dir.write("closed.dxf", closed.text()), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  expect_loop(d.outline.loops[0], kPi * r * r, 2 * kPi * r, -r, -r, r, r);
  EXPECT_TRUE(has_warning(d, "interpolated 1 SPLINE entity"));

  // Open half circle through 19 points with end tangents, closed by a LINE.
  Dxf open;
  open.entity("SPLINE").g(70, 8).g(71, 3).g(72, 0).g(73, 0).g(74, 19);
  open.xy(12, {0, 1}).g(32, 0.0).xy(13, {0, -1}).g(33, 0.0);
  for (int k = 0; k <= 18; ++k)
    open.xy(11, {r * std::cos(k * kPi / 18), r * std::sin(k * kPi / 18)}).g(31, 0.0);
  open.line({-r, 0}, {r, 0});
  d = read_dxf(dir.write("open.dxf", open.text()), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  expect_loop(d.outline.loops[0], kPi * r * r / 2, kPi * r + 2 * r, -r, 0, r, r);
}

TEST(DxfEntities, PartialEllipseAndNegativeExtrusion) {
  TempDir dir;
  Dxf dxf;
  // Upper half of an ellipse (a = 150, b = 75) closed by its major axis.
  dxf.entity("ELLIPSE").xy(10, {0, 0}).xy(11, {150, 0}).g(40, 0.5).g(41, 0.0).g(42, kPi);
  dxf.line({-150, 0}, {150, 0});
  // A circle and an arc whose OCS is mirrored (extrusion -Z): OCS x becomes -x.
  dxf.circle({1000, 0}, 50).g(210, 0.0).g(220, 0.0).g(230, -1.0);
  // Half disc at x in [500, 700], y >= 0 in world: OCS arc from 0 to 180 about (-600, 0).
  dxf.arc({-600, 0}, 100, 0, 180).g(210, 0.0).g(220, 0.0).g(230, -1.0);
  dxf.line({500, 0}, {700, 0});
  // The upper half of an ellipse (a = 40, b = 20) about (-2000, 0), in world coordinates as
  // ELLIPSE is: the -Z extrusion turns its parameter, so it is drawn below its major axis.
  dxf.entity("ELLIPSE").xy(10, {-2000, 0}).xy(11, {40, 0}).g(40, 0.5).g(41, 0.0).g(42, kPi);
  dxf.g(210, 0.0).g(220, 0.0).g(230, -1.0);
  dxf.line({-2040, 0}, {-1960, 0});
  const Drawing d = read_dxf(dir.write("e.dxf", dxf.text()), {});
  ASSERT_EQ(d.outline.loops.size(), 4u);
  expect_loop(loop_near(d, -2000, -10), kPi * 40 * 20 / 2,
              2 * 40 * std::comp_ellint_2(std::sqrt(1 - 0.25)) + 80, -2040, -20, -1960, 0);
  expect_loop(loop_near(d, 0, 37), kPi * 150 * 75 / 2,
              2 * 150 * std::comp_ellint_2(std::sqrt(1 - 0.25)) + 300, -150, 0, 150, 75);
  expect_loop(loop_near(d, -1000, 0), kPi * 2500, 100 * kPi, -1050, -50, -950, 50);
  expect_loop(loop_near(d, 600, 50), kPi * 5000, 100 * kPi + 200, 500, 0, 700, 100);
}

// fuzz_dxf: an ELLIPSE whose start parameter was 4.4e97 hung the reader (adding 2 pi to it
// until it passed the end parameter never did). Parameters far outside a turn are taken to
// one turn: the same half ellipse as its parameters within the first turn.
TEST(DxfEntities, EllipseParametersFarOutsideATurnAreOneTurn) {
  TempDir dir;
  const double far_start = 7e96 * 2 * kPi;  // far beyond where adding 2 pi changes a double
  const double t0 = std::fmod(far_start, 2 * kPi);
  // Half the ellipse (a = 150, b = 75) from t0, closed by the chord between its ends.
  const Point end{150 * std::cos(t0), 75 * std::sin(t0)};
  const auto half = [&](double start) {
    Dxf dxf;
    dxf.entity("ELLIPSE").xy(10, {0, 0}).xy(11, {150, 0}).g(40, 0.5).g(41, start).g(42, t0 + kPi);
    dxf.line(-1.0 * end, end);
    return read_dxf(dir.write("far.dxf", dxf.text()), {});
  };
  const Drawing far = half(far_start), near = half(t0);
  ASSERT_EQ(far.outline.loops.size(), 1u);
  ASSERT_EQ(near.outline.loops.size(), 1u);
  const auto& a = far.outline.loops[0].points;
  const auto& b = near.outline.loops[0].points;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_LT(kerf::geometry::distance(a[i], b[i]), 1e-9) << i;  // fmod's rounding
}

TEST(DxfEntities, InsertArraysMirrorsAndBasePoint) {
  TempDir dir;
  Dxf dxf;
  // A block with a 40 x 20 rectangle drawn from (10, 10), base point (10, 10).
  dxf.begin_block("R", {10, 10}).lwpolyline({{10, 10, 0}, {50, 10, 0}, {50, 30, 0}, {10, 30, 0}}, true, "0").end_block();
  // MINSERT: 3 columns 100 apart, 2 rows 50 apart, rotated 90 degrees at (1000, 0).
  dxf.insert("R", {1000, 0}, 1, 1, 90).g(70, 3).g(71, 2).g(44, 100.0).g(45, 50.0);
  // Mirrored in x at (0, 0): occupies x in [-40, 0].
  dxf.insert("R", {0, 0}, -1, 1, 0);
  const Drawing d = read_dxf(dir.write("m.dxf", dxf.text()), {});
  ASSERT_EQ(d.outline.loops.size(), 7u);
  expect_loop(loop_near(d, -20, 10), 800, 120, -40, 0, 0, 20);
  // Rotated by 90: local (x, y) -> (-y, x); column offsets along the rotated x axis.
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 2; ++r) {
      const double x0 = 1000 - 50.0 * r - 20, y0 = 100.0 * c;
      expect_loop(loop_near(d, x0 + 10, y0 + 20), 800, 120, x0, y0, x0 + 20, y0 + 40);
    }
}

TEST(DxfEntities, PaperSpaceAndZeroLengthEntitiesAreSkipped) {
  TempDir dir;
  Dxf dxf;
  dxf.square(0, 0, 100);
  dxf.line({0, 0}, {0, 0});
  const std::string zero_handle = dxf.last_handle();
  dxf.circle({500, 500}, 20).g(67, 1);
  const Drawing d = read_dxf(dir.write("p.dxf", dxf.text()), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  EXPECT_TRUE(has_warning(d, "only model space")) << ::testing::PrintToString(d.warnings);
  EXPECT_TRUE(has_warning(d, "zero length")) << ::testing::PrintToString(d.warnings);
  EXPECT_TRUE(has_warning(d, zero_handle));
}

TEST(DxfEntities, CrLfLineEndingsAndComments) {
  TempDir dir;
  std::string text = "999\ncomment\n" + Dxf().square(0, 0, 100).text();
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Drawing d = read_dxf(dir.write("crlf.dxf", crlf), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  EXPECT_NEAR(area(d.outline.loops[0]), 10000, 1e-9);
}

// A byte order mark before the first group, then a comment (as some exporters write it).
// dxflib replays the previous LWPOLYLINE's vertices for one without a count (group 90): an
// empty LWPOLYLINE after a square was a second square (and "merged 2 loops").
TEST(DxfEntities, AnEmptyLwPolylineIsNotACopyOfTheOneBefore) {
  TempDir dir;
  Dxf dxf;
  dxf.square(0, 0, 10);
  dxf.entity("LWPOLYLINE").g(70, 1);
  const Drawing d = read_dxf(dir.write("empty.dxf", dxf.text()), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  EXPECT_FALSE(has_warning(d, "merged"));
  EXPECT_TRUE(has_warning(d, "skipped 1 LWPOLYLINE entity"));
}

TEST(DxfEntities, AByteOrderMarkBeforeAComment) {
  TempDir dir;
  for (const std::string& head : {std::string(), std::string("999\nmade by a CAD program\n")}) {
    const Drawing d = read_dxf(dir.write("bom.dxf", "\xEF\xBB\xBF" + head + Dxf().square(0, 0, 100).text()), {});
    ASSERT_EQ(d.outline.loops.size(), 1u) << head;
    EXPECT_NEAR(area(d.outline.loops[0]), 10000, 1e-9) << head;
  }
}

// A program that sets a global locale with a decimal comma: dxflib reads numbers through it,
// so the reader reads in "C" and puts the program's locale back.
TEST(DxfEntities, AGlobalLocaleWithADecimalCommaChangesNoNumber) {
  struct Comma : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
  };
  TempDir dir;
  const std::string path = dir.write("square.dxf", Dxf().square(0, 0, 100.5).text());
  const std::locale comma(std::locale::classic(), new Comma);
  const std::locale before = std::locale::global(comma);
  double a = 0;
  try {
    a = area(read_dxf(path, {}).outline.loops.at(0));
  } catch (...) {
    std::locale::global(before);
    throw;
  }
  const bool kept = std::locale() == comma;
  std::locale::global(before);
  EXPECT_NEAR(a, 100.5 * 100.5, 1e-9);
  EXPECT_TRUE(kept) << "the program's locale was not put back";
}

// ---------------------------------------------------------------------------------
// Layers and warnings.

// What the drawing hides is not cut: entities on frozen or off layers are skipped with a
// warning, unless --layer names the layer.
TEST(DxfLayers, FrozenAndOffLayersAreSkippedUnlessNamed) {
  TempDir dir;
  Dxf dxf;
  dxf.layer("CUT", 0, 7).layer("FROZEN", 1, 7).layer("OFF", 0, -7);
  dxf.square(0, 0, 100, "CUT").square(200, 0, 100, "FROZEN").square(400, 0, 100, "OFF");
  dxf.begin_block("B").square(0, 0, 50, "0").end_block();
  dxf.insert("B", {0, 300}, 1, 1, 0, "frozen");  // its layer-0 square takes the frozen layer
  const std::string path = dir.write("hidden.dxf", dxf.text());

  Drawing d = read_dxf(path, {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  expect_box(box(d.outline.loops[0]), 0, 0, 100, 100);
  EXPECT_TRUE(has_warning(d, "skipped 3 entities on frozen or off layers: FROZEN (1), OFF (1), frozen (1)"))
      << (d.warnings.empty() ? "" : d.warnings.front());
  d = read_dxf(path, only({"frozen", "OFF"}));
  EXPECT_EQ(d.outline.loops.size(), 3u);
}

TEST(DxfLayers, FilterUsesTheEffectiveLayerCaseInsensitively) {
  TempDir dir;
  Dxf dxf;
  // In block B: a square on layer 0 (takes the INSERT's layer) and one on OTHER.
  dxf.begin_block("B").square(0, 0, 100, "0").square(200, 0, 100, "OTHER").end_block();
  dxf.insert("B", {0, 0}, 1, 1, 0, "Cut");
  dxf.square(0, 500, 100, "OTHER");
  const std::string path = dir.write("l.dxf", dxf.text());

  Drawing d = read_dxf(path, only({"cut"}));
  ASSERT_EQ(d.outline.loops.size(), 1u);
  expect_box(box(d.outline.loops[0]), 0, 0, 100, 100);
  EXPECT_TRUE(has_warning(d, "layer filter skipped 2 entities on OTHER"));

  d = read_dxf(path, only({"OTHER"}));
  EXPECT_EQ(d.outline.loops.size(), 2u);
  d = read_dxf(path, {});
  EXPECT_EQ(d.outline.loops.size(), 3u);

  const std::string msg = error_of(path, only({"NOPE"}));
  EXPECT_NE(msg.find("no entities on layer(s) NOPE"), std::string::npos) << msg;
  EXPECT_NE(msg.find("OTHER"), std::string::npos) << msg;
}

TEST(DxfWarnings, UnsupportedEntitiesOneLinePerType) {
  TempDir dir;
  Dxf dxf;
  dxf.square(0, 0, 100);
  std::vector<std::string> texts;
  for (int i = 0; i < 2; ++i) {
    dxf.entity("TEXT").xy(10, {10.0 * i, 10}).g(40, 2.5).g(1, "hello");
    texts.push_back(dxf.last_handle());
  }
  dxf.entity("MTEXT").xy(10, {0, 0}).g(40, 2.5).g(1, "note");
  dxf.entity("POINT").xy(10, {1, 1});
  dxf.entity("SOLID").xy(10, {0, 0}).xy(11, {1, 0}).xy(12, {0, 1}).xy(13, {1, 1});
  dxf.entity("3DFACE").xy(10, {0, 0}).xy(11, {1, 0}).xy(12, {0, 1}).xy(13, {1, 1});
  dxf.entity("HATCH").xy(10, {0, 0}).g(2, "SOLID").g(70, 1).g(91, 0);
  dxf.entity("WIPEOUT").xy(10, {0, 0});
  const Drawing d = read_dxf(dir.write("w.dxf", dxf.text()), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  EXPECT_TRUE(has_warning(d, "skipped 2 TEXT entities (handles " + texts[0] + ", " + texts[1] + ")"))
      << ::testing::PrintToString(d.warnings);
  for (const char* type : {"MTEXT", "POINT", "SOLID", "3DFACE", "HATCH", "WIPEOUT"})
    EXPECT_TRUE(has_warning(d, std::string("skipped 1 ") + type + " entity")) << type;
  EXPECT_EQ(d.warnings.size(), 7u) << ::testing::PrintToString(d.warnings);
}

}  // namespace
}  // namespace kerf::test::dxf
