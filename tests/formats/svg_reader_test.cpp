// The SVG reader: golden summaries of the samples, the mapping, every path command, units,
// transforms, Inkscape quirks, and one clear InputError for each kind of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "formats/readers.hpp"
#include "geometry/ring.hpp"
#include "tests/support/tolerances.hpp"

namespace kerf::formats {
namespace {

namespace fs = std::filesystem;
using geometry::BBox;
using geometry::Loop;
using geometry::Point;
using geometry::Polyline;

constexpr double kPi = std::numbers::pi;
constexpr double kPx = 25.4 / 96.0;

std::string sample(const std::string& name) { return std::string(KERF_SOURCE_DIR) + "/samples/" + name; }
std::string bad(const std::string& name) {
  return std::string(KERF_SOURCE_DIR) + "/tests/data/svg/" + name;
}

Drawing read(const std::string& path) { return read_svg(path, ReadOptions{}); }

double area(const Loop& l) { return std::abs(geometry::signed_area(l.points)); }
double length(const Loop& l) { return geometry::perimeter(l.points); }

// The loop whose origin names `needle` (an id="..." or a tag).
const Loop& loop_of(const Drawing& d, const std::string& needle) {
  for (const Loop& l : d.outline.loops)
    if (l.origin.find(needle) != std::string::npos) return l;
  ADD_FAILURE() << "no loop from " << needle;
  static const Loop none;
  return none;
}

void expect_rel(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
}

// A flattened curve's area: within kAreaRelative, or for small shapes within the bound that
// constant stands for, (2/3) * chord tolerance * perimeter.
void expect_area(const Loop& l, double expected, const char* what) {
  const double bound = 2.0 / 3.0 * ReadOptions{}.tol.chord * length(l);
  EXPECT_NEAR(area(l), expected, std::max(test::kAreaRelative * expected, bound)) << what;
}

void expect_bbox(const BBox& b, double xmin, double ymin, double xmax, double ymax,
                 double tol = test::kBBoxMm) {
  EXPECT_NEAR(b.xmin, xmin, tol);
  EXPECT_NEAR(b.ymin, ymin, tol);
  EXPECT_NEAR(b.xmax, xmax, tol);
  EXPECT_NEAR(b.ymax, ymax, tol);
}

bool has_warning(const Drawing& d, const std::string& needle) {
  return std::any_of(d.warnings.begin(), d.warnings.end(),
                     [&](const std::string& w) { return w.find(needle) != std::string::npos; });
}

// SVG text written to a file of the test's own, so tests can run in parallel.
class SvgText : public ::testing::Test {
 protected:
  std::string write(const std::string& body, const std::string& svg_attributes =
                                                 R"(width="100mm" height="100mm" viewBox="0 0 100 100")") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(::testing::TempDir()) / "kerf_svg_test";
    fs::create_directories(dir);
    const fs::path path =
        dir / (std::string(info->test_suite_name()) + "_" + info->name() + "_" +
               std::to_string(counter_++) + ".svg");
    std::ofstream out(path, std::ios::binary);
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" "
           "xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
        << svg_attributes << ">\n"
        << body << "\n</svg>\n";
    return path.string();
  }

  Drawing read_body(const std::string& body, const std::string& attrs =
                                                 R"(width="100mm" height="100mm" viewBox="0 0 100 100")") {
    return read(write(body, attrs));
  }

  // The message of the InputError reading `body` throws (fails the test if none).
  std::string error_of(const std::string& body) {
    const std::string path = write(body);
    try {
      read(path);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "no InputError for " << body;
    return "";
  }

 private:
  int counter_ = 0;
};

// --------------------------------------------------------------------------------------
// Golden summaries of the samples (figures from scripts/samples/make_svg_samples.py or
// worked by hand as noted).

TEST(SvgSamples, Cardioid) {
  const Drawing d = read(sample("cardioid.svg"));
  EXPECT_EQ(d.format, "svg");
  EXPECT_DOUBLE_EQ(d.mm_per_unit, 1.0);
  EXPECT_EQ(d.units.rfind("mm (", 0), 0u) << d.units;
  ASSERT_EQ(d.outline.loops.size(), 1u);
  ASSERT_EQ(d.outline.parts.size(), 1u);
  EXPECT_TRUE(d.outline.parts[0].holes.empty());
  const double a = 300.0;
  const Loop& l = d.outline.loops[0];
  expect_area(l, 6 * kPi * a * a, "area 6 pi a^2");
  expect_rel(length(l), 16 * a, test::kLengthRelative, "length 16a");
  EXPECT_GT(geometry::signed_area(l.points), 0) << "outer boundary counter-clockwise";
  // x from -3a (t = pi) to 1.5a (cos t = 1/2); |y| up to (3 sqrt 3 / 2) a at t = 2pi/3.
  const double ymax = 1.5 * std::sqrt(3.0) * a;
  expect_bbox(geometry::bounding_box(l.points), -3 * a, -ymax, 1.5 * a, ymax);
  // The cusp stays a vertex at (a, 0): the SVG flip maps it where a DXF has it.
  const auto cusp = std::min_element(l.points.begin(), l.points.end(), [](Point p, Point q) {
    return geometry::distance(p, {300, 0}) < geometry::distance(q, {300, 0});
  });
  EXPECT_LT(geometry::distance(*cusp, {300, 0}), 1e-6);
}

TEST(SvgSamples, Blob) {
  const Drawing d = read(sample("blob.svg"));
  ASSERT_EQ(d.outline.loops.size(), 1u);
  const Loop& l = d.outline.loops[0];
  // Exact Bezier area and Gauss-Legendre length from the generator script.
  expect_area(l, 348416.189, "area");
  expect_rel(length(l), 2150.672, test::kLengthRelative, "length");
  expect_bbox(geometry::bounding_box(l.points), -353.134, -327.166, 353.213, 282.199);
  EXPECT_TRUE(has_warning(d, "empty subpath")) << "the trailing m 0,0";
}

TEST(SvgSamples, Keyhole) {
  const Drawing d = read(sample("keyhole.svg"));
  ASSERT_EQ(d.outline.loops.size(), 2u) << "the hidden layer's frame is not drawn";
  ASSERT_EQ(d.outline.parts.size(), 1u);
  ASSERT_EQ(d.outline.parts[0].holes.size(), 1u);
  // Plate 500 x 400, corner radius 40: area w h - (4 - pi) r^2, length 2(w + h) - 8r + 2 pi r.
  const Loop& plate = loop_of(d, "id=\"plate\"");
  EXPECT_FALSE(plate.is_hole());
  expect_area(plate, 500 * 400 - (4 - kPi) * 1600, "plate area");
  expect_rel(length(plate), 1800 - 320 + 80 * kPi, test::kLengthRelative, "plate length");
  expect_bbox(geometry::bounding_box(plate.points), -250, -200, 250, 200);
  // Circle r 50 less the cap below the slot's chord (half width 15 at depth h = sqrt(50^2 -
  // 15^2)), plus the slot 30 wide from there to 120 below the circle.
  const Loop& hole = loop_of(d, "id=\"keyhole\"");
  EXPECT_TRUE(hole.is_hole());
  EXPECT_LT(geometry::signed_area(hole.points), 0) << "holes clockwise";
  const double h = std::sqrt(2500.0 - 225.0), side = 170 - h;
  const double cap = 2500 * std::acos(h / 50) - h * 15;
  expect_area(hole, kPi * 2500 - cap + 30 * side, "hole area");
  expect_rel(length(hole), 50 * (2 * kPi - 2 * std::asin(0.3)) + 2 * side + 30,
             test::kLengthRelative, "hole length");
  expect_bbox(geometry::bounding_box(hole.points), -50, -120, 50, 100);
  EXPECT_TRUE(has_warning(d, "display:none"));
}

TEST(SvgSamples, SquareInSquare) {
  const Drawing d = read(sample("square_in_square.svg"));
  ASSERT_EQ(d.outline.loops.size(), 1u) << "one boundary running in through the channel";
  const Loop& l = d.outline.loops[0];
  // 600^2 less the 200^2 pocket and the 20 x 200 channel; the length is the outer square
  // and the pocket, each less the channel's 20 mm mouth, plus both channel sides.
  EXPECT_NEAR(area(l), 600.0 * 600 - 200 * 200 - 20 * 200, 1e-6);
  EXPECT_NEAR(length(l), 2400 - 20 + 800 - 20 + 2 * 200, 1e-6);
  expect_bbox(geometry::bounding_box(l.points), 0, -600, 600, 0, 1e-9);
  EXPECT_TRUE(has_warning(d, "empty subpath"));
}

TEST(SvgSamples, SquareMatchesTheDxfSquare) {
  const Drawing d = read(sample("square.svg"));
  ASSERT_EQ(d.outline.loops.size(), 1u);
  const Loop& l = d.outline.loops[0];
  EXPECT_NEAR(area(l), 360000, 1e-6);
  expect_bbox(geometry::bounding_box(l.points), 0, 0, 600, 600, 1e-9);
}

TEST(SvgSamples, UnitsInches) {
  const Drawing d = read(sample("units_inches.svg"));
  EXPECT_NEAR(d.mm_per_unit, kPx, 1e-12);
  EXPECT_EQ(d.units.rfind("px (width=10in", 0), 0u) << d.units;
  ASSERT_EQ(d.outline.loops.size(), 6u);
  ASSERT_EQ(d.outline.parts.size(), 1u);
  EXPECT_EQ(d.outline.parts[0].holes.size(), 5u);
  const double s = kPx;
  // Octagon 880 x 688 px less four corner triangles of legs 40 px.
  const Loop& plate = loop_of(d, "id=\"plate\"");
  expect_rel(area(plate), (880.0 * 688 - 3200) * s * s, test::kTightRelative, "plate area");
  expect_rel(length(plate), (2 * 800 + 2 * 608 + 160 * std::sqrt(2.0)) * s, test::kTightRelative,
             "plate length");
  expect_bbox(geometry::bounding_box(plate.points), 40 * s, -728 * s, 920 * s, -40 * s, 1e-9);
  // r = 96 px is one inch.
  const Loop& inch = loop_of(d, "id=\"hole-1in\"");
  expect_area(inch, kPi * 25.4 * 25.4, "1 in circle");
  expect_rel(length(inch), 2 * kPi * 25.4, test::kLengthRelative, "1 in circle length");
  expect_bbox(geometry::bounding_box(inch.points), 104 * s, -296 * s, 296 * s, -104 * s);
  const Loop& half = loop_of(d, "<circle> at line");
  expect_area(half, kPi * 12.7 * 12.7, "half inch circle");
  expect_area(loop_of(d, "slot-ellipse"), kPi * 38.1 * 19.05, "ellipse");
  // The polyline closes by its ends meeting: a 180 px square.
  const Loop& window = loop_of(d, "id=\"window\"");
  expect_rel(area(window), 180.0 * 180 * s * s, test::kTightRelative, "window");
  // translate(750,560) rotate(-30) scale(2,1) on a circle r 40: an ellipse of semi-axes
  // 80 and 40 px at 30 degrees; half extents sqrt(a^2 cos^2 + b^2 sin^2) and so on.
  const Loop& turned = loop_of(d, "turned-ellipse");
  const double ea = 80 * s, eb = 40 * s;
  expect_area(turned, kPi * ea * eb, "turned ellipse area");
  const double ramanujan = kPi * (3 * (ea + eb) - std::sqrt((3 * ea + eb) * (ea + 3 * eb)));
  expect_rel(length(turned), ramanujan, test::kLengthRelative, "turned ellipse length");
  const double hw = std::sqrt(ea * ea * 0.75 + eb * eb * 0.25);
  const double hh = std::sqrt(ea * ea * 0.25 + eb * eb * 0.75);
  expect_bbox(geometry::bounding_box(turned.points), 750 * s - hw, -560 * s - hh, 750 * s + hw,
              -560 * s + hh);
  EXPECT_TRUE(has_warning(d, "<text> elements skipped")) << "text is warned about";
  EXPECT_TRUE(has_warning(d, "skipped: only shapes are cut: 1 ("));
}

// --------------------------------------------------------------------------------------
// Mapping and units.

TEST_F(SvgText, YFlipAboutTheOrigin) {
  const Drawing d = read_body(R"(<polygon points="10,20 30,20 30,40"/>)");
  ASSERT_EQ(d.outline.loops.size(), 1u);
  const Polyline& p = d.outline.loops[0].points;
  EXPECT_NE(std::find(p.begin(), p.end(), Point{10, -20}), p.end());
  EXPECT_NE(std::find(p.begin(), p.end(), Point{30, -40}), p.end());
}

TEST_F(SvgText, WidthUnits) {
  const std::pair<const char*, double> units[] = {
      {"mm", 1.0}, {"cm", 10.0}, {"in", 25.4}, {"pt", 25.4 / 72}, {"pc", 25.4 / 6},
      {"px", kPx}, {"", kPx}};
  for (auto [unit, mm] : units) {
    const std::string attrs = std::string("width=\"100") + unit + "\" height=\"50" + unit +
                              "\" viewBox=\"0 0 100 50\"";
    const Drawing d = read_body(R"(<rect x="10" y="10" width="20" height="10"/>)", attrs);
    EXPECT_NEAR(d.mm_per_unit, mm, 1e-12 * mm) << unit;
    ASSERT_EQ(d.outline.loops.size(), 1u);
    expect_rel(area(d.outline.loops[0]), 200 * mm * mm, test::kTightRelative, unit);
    expect_bbox(geometry::bounding_box(d.outline.loops[0].points), 10 * mm, -20 * mm, 30 * mm,
                -10 * mm, 1e-9);
    EXPECT_NE(d.units.find(std::string("width=100") + unit), std::string::npos) << d.units;
  }
}

TEST_F(SvgText, ScaleFromViewBox) {
  // 210 mm over 105 user units: 2 mm per unit.
  const Drawing d = read_body(R"(<rect width="10" height="10"/>)",
                              R"(width="210mm" height="297mm" viewBox="0 0 105 148.5")");
  EXPECT_DOUBLE_EQ(d.mm_per_unit, 2.0);
  EXPECT_EQ(d.units, "2 mm (width=210mm, height=297mm, viewBox 0 0 105 148.5)");
  expect_rel(area(d.outline.loops[0]), 400, test::kTightRelative, "area");
}

TEST_F(SvgText, NoWidthHeightMeansPixels) {
  const Drawing d = read_body(R"(<rect width="96" height="96"/>)", R"(viewBox="0 0 200 200")");
  EXPECT_DOUBLE_EQ(d.mm_per_unit, kPx);
  EXPECT_EQ(d.units.rfind("px (", 0), 0u) << d.units;
  expect_rel(area(d.outline.loops[0]), 25.4 * 25.4, test::kTightRelative, "one square inch");
  const Drawing bare = read_body(R"(<rect width="96" height="96"/>)", "");
  EXPECT_DOUBLE_EQ(bare.mm_per_unit, kPx);
  EXPECT_NE(bare.units.find("no width/height"), std::string::npos) << bare.units;
  // Width without a viewBox: user units stay px.
  const Drawing nobox = read_body(R"(<rect width="96" height="96"/>)", R"(width="100mm")");
  EXPECT_DOUBLE_EQ(nobox.mm_per_unit, kPx);
}

TEST_F(SvgText, AspectDisagreementFollowsPreserveAspectRatio) {
  const std::string rect = R"(<rect width="10" height="10"/>)";
  const std::string size = R"(width="200mm" height="100mm" viewBox="0 0 100 100")";
  const Drawing meet = read_body(rect, size);
  EXPECT_DOUBLE_EQ(meet.mm_per_unit, 1.0) << "meet: the smaller scale";
  EXPECT_TRUE(has_warning(meet, "differ in aspect"));
  const Drawing slice = read_body(rect, size + R"( preserveAspectRatio="xMinYMin slice")");
  EXPECT_DOUBLE_EQ(slice.mm_per_unit, 2.0) << "slice: the larger";
  const Drawing none = read_body(rect, size + R"( preserveAspectRatio="none")");
  expect_bbox(geometry::bounding_box(none.outline.loops[0].points), 0, -10, 20, 0, 1e-9);
}

TEST_F(SvgText, NestedLengthUnitsUse96PerInch) {
  // A 1in-wide rect inside a px document is 96 user units: 25.4 mm.
  const Drawing d = read_body(R"(<rect width="1in" height="10mm"/>)", "");
  expect_bbox(geometry::bounding_box(d.outline.loops[0].points), 0, -10, 25.4, 0, 1e-9);
}

// --------------------------------------------------------------------------------------
// Path data: every command, absolute and relative.

TEST_F(SvgText, EveryPathCommandAbsoluteAndRelativeGiveTheSameLoop) {
  const char* forms[] = {
      // Absolute.
      "M 0 0 L 100 0 H 150 V 50 C 150 80 130 100 100 100 S 50 80 40 60 Q 20 60 20 40 "
      "T 0 20 A 10 10 0 0 1 0 0 Z",
      // Relative.
      "m 0 0 l 100 0 h 50 v 50 c 0 30 -20 50 -50 50 s -50 -20 -60 -40 q -20 0 -20 -20 "
      "t -20 -20 a 10 10 0 0 1 0 -20 z",
      // Compact, as some writers do.
      "M0,0L100,0H150V50C150,80,130,100,100,100S50,80,40,60Q20,60,20,40T0,20A10,10,0,0,1,0,0Z",
      // The shorthands spelled out: S reflects (130,100) about (100,100), T reflects
      // (20,60) about (20,40).
      "M 0 0 L 100 0 L 150 0 L 150 50 C 150 80 130 100 100 100 C 70 100 50 80 40 60 "
      "Q 20 60 20 40 Q 20 20 0 20 A 10 10 0 0 1 0 0 Z",
      // Mixed, with an implicit lineto after m.
      "m 0,0 100,0 H 150 v 50 C 150 80 130 100 100 100 s -50 -20 -60 -40 Q 20 60 20 40 "
      "t -20 -20 A 10 10 0 0 1 0 0 z",
  };
  std::vector<Drawing> drawings;
  for (const char* d : forms)
    drawings.push_back(read_body(std::string("<path d=\"") + d + "\"/>", ""));
  const Loop& ref = drawings[0].outline.loops.at(0);
  for (size_t i = 1; i < drawings.size(); ++i) {
    ASSERT_EQ(drawings[i].outline.loops.size(), 1u) << forms[i];
    const Loop& l = drawings[i].outline.loops[0];
    EXPECT_EQ(l.points.size(), ref.points.size()) << forms[i];
    expect_rel(area(l), area(ref), 1e-9, forms[i]);
    expect_rel(length(l), length(ref), 1e-9, forms[i]);
    const BBox a = geometry::bounding_box(l.points), b = geometry::bounding_box(ref.points);
    expect_bbox(a, b.xmin, b.ymin, b.xmax, b.ymax, 1e-9);
  }
  // The arc bulges to x < 0 with radius 10 px.
  const BBox b = geometry::bounding_box(ref.points);
  EXPECT_NEAR(b.xmin, -10 * kPx, test::kBBoxMm);
  EXPECT_NEAR(b.xmax, 150 * kPx, 1e-9);
  EXPECT_NEAR(b.ymin, -100 * kPx, 1e-9);
}

TEST_F(SvgText, ArcsCircleAndEllipse) {
  // Two half-circle arcs.
  const Drawing c = read_body(R"(<path d="M 70 50 A 20 20 0 0 1 30 50 A 20 20 0 0 1 70 50 Z"/>)");
  expect_area(c.outline.loops.at(0), kPi * 400, "circle by arcs");
  // Radii too small are scaled up (SVG F.6.6): each arc becomes a half circle of r 20.
  const Drawing up = read_body(R"(<path d="M 70 50 A 1 1 0 0 1 30 50 A 1 1 0 0 1 70 50 z"/>)");
  expect_area(up.outline.loops.at(0), kPi * 400, "scaled radii");
  // A full ellipse rx 40 ry 10 turned 30 degrees, as two arcs between the ends of its major axis.
  const double ca = std::cos(kPi / 6), sa = std::sin(kPi / 6);
  const double x1 = 50 + 40 * ca, y1 = 50 + 40 * sa, x2 = 50 - 40 * ca, y2 = 50 - 40 * sa;
  const std::string d = "M " + std::to_string(x1) + " " + std::to_string(y1) + " A 40 10 30 0 1 " +
                        std::to_string(x2) + " " + std::to_string(y2) + " A 40 10 30 0 1 " +
                        std::to_string(x1) + " " + std::to_string(y1) + " Z";
  const Drawing e = read_body("<path d=\"" + d + "\"/>");
  expect_area(e.outline.loops.at(0), kPi * 400, "ellipse by arcs");
  // ry > rx takes the other branch of the flattening.
  const Drawing tall = read_body(R"(<path d="M 50 10 A 10 40 0 0 1 50 90 A 10 40 0 0 1 50 10 Z"/>)");
  expect_area(tall.outline.loops.at(0), kPi * 400, "tall ellipse");
  expect_bbox(geometry::bounding_box(tall.outline.loops.at(0).points), 40, -90, 60, -10);
}

TEST_F(SvgText, BasicShapes) {
  const Drawing d = read_body(
      R"(<g fill="none"><rect id="r" x="0" y="0" width="100" height="60" rx="10" ry="20"/>
         <circle id="c" cx="30" cy="30" r="10"/>
         <ellipse id="e" cx="70" cy="30" rx="15" ry="8"/></g>)");
  ASSERT_EQ(d.outline.loops.size(), 3u);
  expect_area(loop_of(d, "id=\"r\""), 6000 - (4 - kPi) * 200, "rect rx ry");
  expect_area(loop_of(d, "id=\"c\""), kPi * 100, "circle");
  expect_area(loop_of(d, "id=\"e\""), kPi * 120, "ellipse");
  // rx alone sets ry too.
  const Drawing r = read_body(R"(<rect width="100" height="60" rx="10"/>)");
  expect_area(r.outline.loops.at(0), 6000 - (4 - kPi) * 100, "rx only");
}

// --------------------------------------------------------------------------------------
// Transforms.

struct TransformCase {
  const char* transform;
  double area;
  double xmin, ymin, xmax, ymax;  // mm, after the flip
};

TEST_F(SvgText, Transforms) {
  // The rect x 0..100, y 0..50 (user units = mm here).
  const TransformCase cases[] = {
      {"translate(10,20)", 5000, 10, -70, 110, -20},
      {"translate(10)", 5000, 10, -50, 110, 0},
      {"scale(2,3)", 30000, 0, -150, 200, 0},
      {"scale(2)", 20000, 0, -100, 200, 0},
      {"rotate(90)", 5000, -50, -100, 0, 0},        // (x, y) -> (-y, x)
      {"rotate(90 50 25)", 5000, 25, -75, 75, 25},  // about the rect's centre
      {"skewX(45)", 5000, 0, -50, 150, 0},          // x += y
      {"skewY(45)", 5000, 0, -150, 100, 0},         // y += x
      {"matrix(1 0 0 1 5 6)", 5000, 5, -56, 105, -6},
      {"matrix(0,1,-1,0,0,0)", 5000, -50, -100, 0, 0},  // rotate(90) as a matrix
      {"translate(100,0) scale(2) rotate(90)", 20000, 0, -200, 100, 0},
  };
  for (const TransformCase& c : cases) {
    const Drawing d = read_body(std::string(R"(<rect width="100" height="50" transform=")") +
                                c.transform + "\"/>");
    ASSERT_EQ(d.outline.loops.size(), 1u) << c.transform;
    expect_rel(area(d.outline.loops[0]), c.area, 1e-9, c.transform);
    const BBox b = geometry::bounding_box(d.outline.loops[0].points);
    EXPECT_NEAR(b.xmin, c.xmin, 1e-9) << c.transform;
    EXPECT_NEAR(b.ymin, c.ymin, 1e-9) << c.transform;
    EXPECT_NEAR(b.xmax, c.xmax, 1e-9) << c.transform;
    EXPECT_NEAR(b.ymax, c.ymax, 1e-9) << c.transform;
  }
}

TEST_F(SvgText, NestedGroupTransforms) {
  // Same as "translate(100,0) scale(2) rotate(90)", spread over two groups and the element.
  const Drawing d = read_body(
      R"~(<g transform="translate(100,0)"><g transform="scale(2)">
           <rect width="100" height="50" transform="rotate(90)"/></g></g>)~");
  expect_rel(area(d.outline.loops.at(0)), 20000, 1e-9, "area");
  expect_bbox(geometry::bounding_box(d.outline.loops.at(0).points), 0, -200, 100, 0, 1e-9);
}

// Distance from p to the ellipse (x/a)^2 + (y/b)^2 = 1 near parameters [t0, t1].
double distance_to_ellipse(Point p, double a, double b, double t0, double t1) {
  if (t1 < t0) std::swap(t0, t1);
  if (t1 - t0 > kPi) t0 += 2 * kPi, std::swap(t0, t1);
  auto d2 = [&](double t) {
    const double dx = p.x - a * std::cos(t), dy = p.y - b * std::sin(t);
    return dx * dx + dy * dy;
  };
  for (int i = 0; i < 200; ++i) {
    const double m1 = t0 + (t1 - t0) / 3, m2 = t1 - (t1 - t0) / 3;
    if (d2(m1) < d2(m2)) t1 = m2; else t0 = m1;
  }
  return std::sqrt(d2(0.5 * (t0 + t1)));
}

// Largest distance from a chord's midpoint to the ellipse with semi-axes a, b it flattens.
double worst_chord_error(const Polyline& p, double a, double b) {
  double worst = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Point q = p[i], r = p[(i + 1) % p.size()];
    const double t0 = std::atan2(q.y / b, q.x / a), t1 = std::atan2(r.y / b, r.x / a);
    worst = std::max(worst, distance_to_ellipse(0.5 * (q + r), a, b, t0, t1));
  }
  return worst;
}

TEST_F(SvgText, ChordToleranceHoldsUnderNonUniformScale) {
  // A circle r 10 stretched 20 times in x: an ellipse 200 x 10 whose ends curve with
  // radius 0.5 mm. Every chord must stay within the chord tolerance of it.
  const Drawing d = read_body(R"~(<circle r="10" transform="scale(20,1)"/>)~");
  const Polyline& p = d.outline.loops.at(0).points;
  const double a = 200, b = 10, tol = ReadOptions{}.tol.chord;
  const double worst = worst_chord_error(p, a, b);
  EXPECT_LE(worst, tol * (1 + test::kTightRelative));
  EXPECT_GT(worst, 0.3 * tol) << "and not absurdly fine either";
}

TEST_F(SvgText, ChordToleranceHoldsOnEllipses) {
  // The same ellipse as an element: arcs of 20:1 axes.
  const Drawing d = read_body(R"(<ellipse rx="200" ry="10"/>)");
  const Polyline& p = d.outline.loops.at(0).points;
  const double a = 200, b = 10, tol = ReadOptions{}.tol.chord;
  const double worst = worst_chord_error(p, a, b);
  EXPECT_LE(worst, tol * (1 + test::kTightRelative));
  expect_area(d.outline.loops.at(0), kPi * a * b, "ellipse area");
}

// --------------------------------------------------------------------------------------
// Inkscape quirks and what is not drawn.

TEST_F(SvgText, EmptySubpathsAreSkipped) {
  const Drawing d = read_body(R"(<path d="M 10 10 h 50 v 50 h -50 z m 0 0"/>
                                 <path d="M 5 5"/>
                                 <path d="M 80 80 Z"/>)");
  ASSERT_EQ(d.outline.loops.size(), 1u);
  EXPECT_TRUE(has_warning(d, "skipped 3 empty subpaths"));
}

TEST_F(SvgText, EachSubpathIsItsOwnLoop) {
  // A plate with a hole in one path; and a subpath drawn after Z without a new M: q's second
  // square starts where its first did and shares an edge with it, so the two touching loops
  // are united into one (4 x 8).
  const Drawing d = read_body(
      R"(<path id="p" fill="none" d="M 0 0 H 90 V 90 H 0 Z M 30 30 V 60 H 60 V 30 Z"/>
         <path id="q" style="fill:none" d="M 95 0 h 4 v 4 h -4 z l 0 -4 h 4 v 4 z"/>)");
  ASSERT_EQ(d.outline.loops.size(), 3u);
  EXPECT_EQ(d.outline.parts.size(), 2u);
  EXPECT_NEAR(area(loop_of(d, "id=\"q\"")), 32, 1e-9);
  EXPECT_TRUE(loop_of(d, "id=\"p\"> at line 3, subpath 2").is_hole());
}

TEST_F(SvgText, OpenEndsThatMeetClose) {
  // No Z, but the last point is back at the first within tol.join (0.01 mm).
  const Drawing d = read_body(R"(<path d="M 0 0 L 10 0 L 10 10 L 0.005 0"/>
                                 <polyline points="20,0 30,0 30,10 20,0"/>)");
  EXPECT_EQ(d.outline.loops.size(), 2u);
}

TEST_F(SvgText, HiddenDefsUseTextAndClipping) {
  const Drawing d = read_body(
      R"~(<defs><rect id="tile" width="10" height="10"/></defs>
         <g id="visible">
           <use xlink:href="#tile" x="20" y="0"/>
           <use href="#tile" x="0" y="30" transform="scale(2)"/>
           <rect id="clipped" x="70" y="70" width="10" height="10" clip-path="url(#c)"/>
         </g>
         <g style="display:none"><rect id="hidden1" width="100" height="100"/></g>
         <rect id="hidden2" display="none" width="100" height="100"/>
         <rect id="hidden3" visibility="hidden" width="100" height="100"/>
         <g visibility="hidden"><rect id="shown" x="40" y="0" width="5" height="5" visibility="visible"/></g>
         <text x="0" y="90">one</text><text x="0" y="95">two</text>
         <image width="10" height="10"/>
         <clipPath id="c"><rect width="1" height="1"/></clipPath>)~");
  ASSERT_EQ(d.outline.loops.size(), 4u);
  // use: x/y after the use's own transform: scale(2) translate(0, 30).
  const BBox b = d.outline.bbox();
  expect_bbox(b, 0, -80, 80, 0, 1e-9);
  EXPECT_TRUE(has_warning(d, "display:none) skipped with their content: 2"));
  EXPECT_TRUE(has_warning(d, "visibility:hidden) skipped: 1"));
  EXPECT_TRUE(has_warning(d, "<text> elements skipped: only shapes are cut: 2"));
  EXPECT_TRUE(has_warning(d, "<image> elements skipped"));
  EXPECT_TRUE(has_warning(d, "clip-path ignored"));
  EXPECT_NE(loop_of(d, "shown").origin, "") << "visibility is inherited and can be undone";
}

TEST_F(SvgText, UseOfGroupAndSymbol) {
  const Drawing d = read_body(
      R"(<defs><g id="pair"><rect width="5" height="5"/><rect x="10" width="5" height="5"/></g>
         <symbol id="sym"><circle cx="5" cy="5" r="5"/></symbol></defs>
         <use xlink:href="#pair" x="50" y="50"/>
         <use xlink:href="#sym" x="0" y="80"/>)");
  ASSERT_EQ(d.outline.loops.size(), 3u);
  expect_bbox(d.outline.bbox(), 0, -90, 65, -50);
}

TEST_F(SvgText, NoNamespaceIsReadAsSvg) {
  const std::string path = write("");
  {
    std::ofstream out(path, std::ios::binary);
    out << R"(<svg width="10mm" height="10mm" viewBox="0 0 10 10"><rect width="5" height="5"/></svg>)";
  }
  const Drawing d = read(path);
  EXPECT_EQ(d.outline.loops.size(), 1u);
  EXPECT_TRUE(has_warning(d, "no SVG namespace"));
}

TEST_F(SvgText, UnknownCssAndAttributesAreIgnored) {
  const Drawing d = read_body(
      R"~(<rect width="5" height="5" data-x="1" style="-inkscape-font:x;display:inline-block;fill:url(#g)"
               foo="bar"/><blink/>)~");
  EXPECT_EQ(d.outline.loops.size(), 1u);
}

// --------------------------------------------------------------------------------------
// Bad input: one InputError naming the file, the element or line, and the reason.

struct BadCase {
  const char* file;
  std::vector<const char*> needles;
  bool as_drawn = false;  // an error only with --loops as-drawn: the region rule reads it
};

TEST(SvgBadInput, Files) {
  const BadCase cases[] = {
      {"no_such_file.svg", {"cannot open the file"}},
      {"truncated.svg", {"not well-formed XML", "line "}},
      {"not_svg.svg", {"<html> at line 2", "root element is <html>, not <svg>"}},
      {"random_root.svg", {"<drawing> at line 2", "not an SVG file"}},
      {"garbage.svg", {"not well-formed XML", "line 1"}},
      {"open_subpath.svg", {"<path id=\"open-one\"> at line 4", "open subpath", "(20, -100)",
                            "(120, -150)"}, true},
      {"self_intersecting.svg", {"<path id=\"bowtie\"> at line 3", "intersects itself"}, true},
      {"malformed_path.svg", {"<path id=\"broken\"> at line 4", "invalid d", "L 20 x 30"}},
      {"nan_coordinate.svg", {"<path> at line 3", "invalid d", "NaN"}},
      {"absurd_coordinate.svg", {"<path id=\"far\"> at line 3", "beyond"}},
      {"empty.svg", {"<svg> at line 2", "no closed outline"}},
      {"only_move.svg", {"<svg> at line 2", "no closed outline"}},
  };
  for (const BadCase& c : cases) {
    const std::string path = bad(c.file);
    testing::internal::CaptureStderr();
    testing::internal::CaptureStdout();
    ReadOptions options;
    if (c.as_drawn) options.loops = geometry::LoopMode::AsDrawn;
    try {
      read_svg(path, options);
      ADD_FAILURE() << c.file << " was read";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
      for (const char* n : c.needles) EXPECT_NE(msg.find(n), std::string::npos) << c.file << ": " << msg;
    }
    EXPECT_EQ(testing::internal::GetCapturedStdout(), "") << c.file;
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << c.file << ": nothing printed";
  }
}

TEST_F(SvgText, BadElements) {
  const std::pair<const char*, std::vector<const char*>> cases[] = {
      {R"(<line id="l" x1="0" y1="0" x2="10" y2="10"/>)", {"<line id=\"l\">", "open subpath"}},
      // Inkscape style, one attribute a line: the line named is the one with "<path".
      {"<g>\n<path\n   style=\"fill:none\"\n   d=\"m 0,0 h 10\"\n   id=\"multi\" /></g>",
       {"<path id=\"multi\"> at line 4", "open subpath"}},
      {R"(<polyline fill="none" points="0,0 10,0 10,10"/>)", {"<polyline> at line 3", "open subpath"}},
      {R"(<rect width="10"/>)", {"<rect> at line 3", "required attribute \"height\" is missing"}},
      {R"(<circle r="-5"/>)", {"<circle>", "\"r\" is negative"}},
      {R"~(<rect width="10" height="10" transform="rotate(oops)"/>)~", {"<rect>", "invalid transform"}},
      {R"(<path d="M 0 0 L 1e400 0 L 5 5 Z"/>)", {"<path> at line 3", "invalid d"}},
      {R"~(<rect width="10" height="10" transform="scale(1e300)"/><rect width="10" height="10" transform="scale(1e300)"/>)~",
       {"<rect>", "transform scales beyond"}},
      {R"(<use xlink:href="#nowhere"/>)", {"<use>", "\"#nowhere\", which is not in the file"}},
      {R"(<g id="loop"><use xlink:href="#loop"/></g>)", {"<use>", "which contains it"}},
      {R"(<defs><g id="a"><use xlink:href="#b"/></g><g id="b"><use xlink:href="#a"/></g></defs><use xlink:href="#a"/>)",
       {"<use>", "cycle"}},
  };
  for (const auto& [body, needles] : cases) {
    const std::string msg = error_of(body);
    for (const char* n : needles) EXPECT_NE(msg.find(n), std::string::npos) << body << "\n" << msg;
  }
}

TEST_F(SvgText, BadRootSize) {
  const std::pair<const char*, const char*> cases[] = {
      {R"(width="abc" viewBox="0 0 10 10")", "invalid width \"abc\""},
      {R"(width="10mm" viewBox="0 0 0 10")", "viewBox width and height must be positive"},
      {R"(width="10mm" viewBox="0 0 10")", "invalid viewBox"},
      {R"(width="-10mm" viewBox="0 0 10 10")", "is not positive"},
      {R"(width="10furlong" viewBox="0 0 10 10")", "unknown unit"},
      {R"(width="nan" viewBox="0 0 10 10")", "invalid width"},
  };
  for (auto [attrs, needle] : cases) {
    const std::string path = write(R"(<rect width="5" height="5"/>)", attrs);
    try {
      read(path);
      ADD_FAILURE() << attrs;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("<svg> at line 2"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
}

// libxml2 refuses an attribute over 10 MB unless XML_PARSE_HUGE is set; kerf reads one (a
// 10^6-vertex outline is ~20 MB in one d attribute) under its own limits instead.
TEST_F(SvgText, PathAttributeOverTenMegabytes) {
  // Long numbers put the attribute past libxml2's default with few vertices: a fast test.
  constexpr int kVertices = 250'000;
  std::string d;
  d.reserve(static_cast<size_t>(kVertices) * 48);
  for (int i = 0; i < kVertices; ++i) {
    const double t = 2 * kPi * i / kVertices;
    char buf[64];
    const int len = std::snprintf(buf, sizeof buf, "%c%.15f %.15f ", i == 0 ? 'M' : 'L',
                                  40000 * std::cos(t), 40000 * std::sin(t));
    d.append(buf, static_cast<size_t>(len));
  }
  ASSERT_GT(d.size(), size_t{10'000'000});
  const Drawing dr = read_body("<path d=\"" + d + "Z\"/>",
                               R"(width="100000mm" height="100000mm" viewBox="0 0 100000 100000")");
  ASSERT_EQ(dr.outline.loops.size(), 1u);
  EXPECT_EQ(dr.outline.loops[0].points.size(), static_cast<size_t>(kVertices));
  expect_rel(area(dr.outline.loops[0]), kPi * 40000.0 * 40000.0, test::kAreaRelative, "circle area");
}

TEST_F(SvgText, NestingDeeperThanTheLimitIsRefused) {
  std::string body;
  for (int i = 0; i < 300; ++i) body += "<g>";
  body += R"(<rect width="5" height="5"/>)";
  for (int i = 0; i < 300; ++i) body += "</g>";
  EXPECT_NE(error_of(body).find("nested deeper than 256"), std::string::npos) << error_of(body);
}

}  // namespace
}  // namespace kerf::formats
