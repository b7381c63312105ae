// The mesh reader against analytic figures of the samples (scripts/samples/make_mesh_samples.py),
// degenerate slices, the silhouette, units, a big mesh, and bad inputs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "formats/readers.hpp"
#include "geometry/cgal/polygon_union.hpp"
#include "geometry/ring.hpp"
#include "tests/support/tolerances.hpp"

namespace kerf::formats {
namespace {

namespace fs = std::filesystem;
using geometry::BBox;
using geometry::Loop;
using geometry::Polyline;
using test::kMeshFloatMm;
using test::kMeshFloatRelative;
constexpr double kPi = std::numbers::pi;

::testing::AssertionResult Has(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

::testing::AssertionResult AnyHas(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& l : lines)
    if (l.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  ::testing::AssertionResult r = ::testing::AssertionFailure();
  r << "no line contains '" << part << "':";
  for (const std::string& l : lines) r << "\n  " << l;
  return r;
}

std::string sample(const std::string& name) { return std::string(KERF_SOURCE_DIR) + "/samples/" + name; }
std::string data(const std::string& name) {
  return std::string(KERF_SOURCE_DIR) + "/tests/data/mesh/" + name;
}

// A file in a fresh temporary folder, removed with the test fixture.
class TempFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("kerf_mesh_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  fs::path dir_;
};

struct LoopFigures {
  double area = 0, length = 0;
  BBox box;
  size_t vertices = 0;
  bool hole = false;
};

// Loops by decreasing area, so figures from different files line up.
std::vector<LoopFigures> figures(const Drawing& d) {
  std::vector<LoopFigures> out;
  for (const Loop& l : d.outline.loops)
    out.push_back({std::abs(geometry::signed_area(l.points)), geometry::perimeter(l.points),
                   geometry::bounding_box(l.points), l.points.size(), l.is_hole()});
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.area > b.area; });
  return out;
}

void expect_box(const BBox& b, double xmin, double ymin, double xmax, double ymax, double tol) {
  EXPECT_NEAR(b.xmin, xmin, tol);
  EXPECT_NEAR(b.ymin, ymin, tol);
  EXPECT_NEAR(b.xmax, xmax, tol);
  EXPECT_NEAR(b.ymax, ymax, tol);
}

void expect_rel(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

size_t holes(const Drawing& d) {
  size_t n = 0;
  for (const Loop& l : d.outline.loops) n += l.is_hole();
  return n;
}

// A regular n-gon of radius r (vertices on the circle): area and perimeter.
double ngon_area(int n, double r) { return 0.5 * n * r * r * std::sin(2 * kPi / n); }
double ngon_length(int n, double r) { return 2 * n * r * std::sin(kPi / n); }

// The bracket: plate 300 x 200, round hole r = 30 as a 64-gon at (80, 100), cut-out 80 x 60.
void expect_bracket(const Drawing& d, double scale = 1.0) {
  SCOPED_TRACE(d.path);
  ASSERT_EQ(d.outline.loops.size(), 3u);
  EXPECT_EQ(d.outline.parts.size(), 1u);
  EXPECT_EQ(holes(d), 2u);
  const auto f = figures(d);
  const double s2 = scale * scale, box_tol = kMeshFloatMm * scale;
  EXPECT_FALSE(f[0].hole);
  expect_rel(f[0].area, 60000 * s2, kMeshFloatRelative);
  expect_rel(f[0].length, 1000 * scale, kMeshFloatRelative);
  expect_box(f[0].box, 0, 0, 300 * scale, 200 * scale, box_tol);
  EXPECT_EQ(f[0].vertices, 4u);
  EXPECT_TRUE(f[1].hole);  // the cut-out, 4800 > 2822.9
  expect_rel(f[1].area, 4800 * s2, kMeshFloatRelative);
  expect_rel(f[1].length, 280 * scale, kMeshFloatRelative);
  expect_box(f[1].box, 190 * scale, 70 * scale, 270 * scale, 130 * scale, box_tol);
  EXPECT_EQ(f[1].vertices, 4u);
  EXPECT_TRUE(f[2].hole);
  expect_rel(f[2].area, ngon_area(64, 30) * s2, kMeshFloatRelative);
  expect_rel(f[2].length, ngon_length(64, 30) * scale, kMeshFloatRelative);
  expect_box(f[2].box, 50 * scale, 70 * scale, 110 * scale, 130 * scale, box_tol);
  EXPECT_EQ(f[2].vertices, 64u);
}

// --- golden figures of the samples -------------------------------------------------------

TEST(MeshReader, BracketStl) {
  const Drawing d = read_mesh(sample("bracket.stl"), {});
  EXPECT_EQ(d.format, "mesh");
  EXPECT_EQ(d.units, "mm (assumed; meshes carry no units)");
  EXPECT_EQ(d.mm_per_unit, 1.0);
  EXPECT_TRUE(AnyHas(d.warnings, "section at z = 6 mm"));
  expect_bracket(d);
  // Net area of the part: plate minus both holes.
  const auto f = figures(d);
  expect_rel(f[0].area - f[1].area - f[2].area, 60000 - 4800 - ngon_area(64, 30), kMeshFloatRelative);
}

TEST(MeshReader, ReadsQuietly) {
  // assimp's default logger stays silent; the reader itself never prints.
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  for (const char* name : {"bracket.stl", "bracket.3mf", "disc.obj", "puck.ply", "wedge.stl"})
    read_mesh(sample(name), {});
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(MeshReader, SameBracketFromStlObjOff3mf) {
  // The 3MF holds the bracket centred on its own origin with a build-item transform that
  // moves it back, so this also checks that node transforms apply.
  const Drawing stl = read_mesh(sample("bracket.stl"), {});
  const auto ref = figures(stl);
  for (const std::string& path : {sample("bracket.3mf"), data("bracket.obj"), data("bracket.off")}) {
    const Drawing d = read_mesh(path, {});
    expect_bracket(d);
    if (path.ends_with(".3mf")) {
      EXPECT_EQ(d.units, "mm (assumed; assimp does not report the 3MF unit)");
    }
    const auto f = figures(d);
    ASSERT_EQ(f.size(), ref.size());
    for (size_t i = 0; i < f.size(); ++i) {
      SCOPED_TRACE(path + " loop " + std::to_string(i));
      expect_rel(f[i].area, ref[i].area, kMeshFloatRelative);
      expect_rel(f[i].length, ref[i].length, kMeshFloatRelative);
      expect_box(f[i].box, ref[i].box.xmin, ref[i].box.ymin, ref[i].box.xmax, ref[i].box.ymax,
                 kMeshFloatMm);
      EXPECT_EQ(f[i].vertices, ref[i].vertices);
      EXPECT_EQ(f[i].hole, ref[i].hole);
    }
  }
}

TEST(MeshReader, BracketSilhouette) {
  ReadOptions o;
  o.mesh_outline = MeshOutline::Silhouette;
  const Drawing d = read_mesh(sample("bracket.stl"), o);
  EXPECT_TRUE(AnyHas(d.warnings, "silhouette"));
  expect_bracket(d);
}

TEST(MeshReader, DiscObj) {
  // 256-segment cylinder, quads and 256-gon caps in the file (assimp triangulates them).
  for (MeshOutline mode : {MeshOutline::Section, MeshOutline::Silhouette}) {
    ReadOptions o;
    o.mesh_outline = mode;
    const Drawing d = read_mesh(sample("disc.obj"), o);
    ASSERT_EQ(d.outline.loops.size(), 1u);
    EXPECT_EQ(d.outline.parts.size(), 1u);
    const auto f = figures(d);
    expect_rel(f[0].area, ngon_area(256, 150), kMeshFloatRelative);
    expect_rel(f[0].length, ngon_length(256, 150), kMeshFloatRelative);
    expect_box(f[0].box, -150, -150, 150, 150, kMeshFloatMm);
    EXPECT_EQ(f[0].vertices, 256u);
  }
}

TEST(MeshReader, PuckPly) {
  // Rounded triangle: equilateral side 100 grown by r = 15, each corner a 16-segment arc
  // of 120 degrees, so the three corners make one regular 48-gon of radius 15.
  const double side = 100, rc = 15, R = side / std::sqrt(3.0);
  const double area = std::sqrt(3.0) / 4 * side * side + 3 * side * rc + ngon_area(48, rc);
  const double length = 3 * side + ngon_length(48, rc);
  const Drawing d = read_mesh(sample("puck.ply"), {});
  EXPECT_TRUE(AnyHas(d.warnings, "section at z = 10 mm"));
  ASSERT_EQ(d.outline.loops.size(), 1u);
  const auto f = figures(d);
  expect_rel(f[0].area, area, kMeshFloatRelative);
  expect_rel(f[0].length, length, kMeshFloatRelative);
  expect_box(f[0].box, -side / 2 - rc, -R / 2 - rc, side / 2 + rc, R + rc, kMeshFloatMm);
  EXPECT_EQ(f[0].vertices, 51u);
}

// --- section versus silhouette -----------------------------------------------------------

// wedge.stl: base [0,200]x[0,100] at z = 0 tapers to the waist [70,130]x[10,90] at z = 20,
// which widens to the overhanging top [60,140]x[-30,130] at z = 40.
TEST(MeshReader, WedgeSectionsAndSilhouetteDiffer) {
  struct Case {
    double z, area, xmin, ymin, xmax, ymax;
  };
  // z = 20 is the default (middle): the waist's vertices and edges lie in the plane.
  for (const Case& c : {Case{20, 4800, 70, 10, 130, 90}, Case{10, 11700, 35, 5, 165, 95},
                        Case{30, 8400, 65, -10, 135, 110}, Case{0, 20000, 0, 0, 200, 100},
                        Case{40, 12800, 60, -30, 140, 130}}) {
    SCOPED_TRACE("z = " + std::to_string(c.z));
    ReadOptions o;
    if (c.z != 20) o.slice_z = c.z;
    const Drawing d = read_mesh(sample("wedge.stl"), o);
    ASSERT_EQ(d.outline.loops.size(), 1u);
    const auto f = figures(d);
    expect_rel(f[0].area, c.area, kMeshFloatRelative);
    expect_rel(f[0].length, 2 * (c.xmax - c.xmin + c.ymax - c.ymin), kMeshFloatRelative);
    expect_box(f[0].box, c.xmin, c.ymin, c.xmax, c.ymax, kMeshFloatMm);
    EXPECT_EQ(f[0].vertices, 4u);
  }
  // The silhouette is the base and the top together: a cross of 12 corners, though no
  // section has that shape. The top's triangles overlap the base's sloped sides in projection.
  ReadOptions o;
  o.mesh_outline = MeshOutline::Silhouette;
  const Drawing d = read_mesh(sample("wedge.stl"), o);
  ASSERT_EQ(d.outline.loops.size(), 1u);
  const auto f = figures(d);
  expect_rel(f[0].area, 200 * 100 + 80 * 160 - 80 * 100, kMeshFloatRelative);
  expect_rel(f[0].length, 720, kMeshFloatRelative);
  expect_box(f[0].box, 0, -30, 200, 130, kMeshFloatMm);
  EXPECT_EQ(f[0].vertices, 12u);
}

TEST(MeshReader, WedgeSweep) {
  // The section's width and depth are linear in z on each frustum; 81 heights, including
  // the base, the waist and the top where vertices lie in the plane.
  for (int k = 0; k <= 80; ++k) {
    const double z = 0.5 * k;
    SCOPED_TRACE("z = " + std::to_string(z));
    const double w = z <= 20 ? 200 - 7 * z : 60 + (z - 20);
    const double h = z <= 20 ? 100 - z : 80 + 4 * (z - 20);
    ReadOptions o;
    o.slice_z = z;
    const Drawing d = read_mesh(sample("wedge.stl"), o);
    ASSERT_EQ(d.outline.loops.size(), 1u);
    const auto f = figures(d);
    expect_rel(f[0].area, w * h, kMeshFloatRelative);
    EXPECT_NEAR(0.5 * (f[0].box.xmin + f[0].box.xmax), 100, kMeshFloatMm);
    EXPECT_NEAR(0.5 * (f[0].box.ymin + f[0].box.ymax), 50, kMeshFloatMm);
    EXPECT_EQ(f[0].vertices, 4u);
  }
}

TEST(MeshReader, PrismsAtAnyHeight) {
  // Prisms have one section wherever the plane is. At z = 0 and z = 12 every cap triangle
  // lies in the plane: the perturbation still gives the plate's outline.
  for (double z : {0.0, 1e-12, 0.25, 3.0, 6.0, 9.75, 12.0 - 1e-12, 12.0}) {
    ReadOptions o;
    o.slice_z = z;
    expect_bracket(read_mesh(sample("bracket.stl"), o));
  }
  for (double z : {0.0, 7.5, 20.0}) {
    ReadOptions o;
    o.slice_z = z;
    EXPECT_EQ(read_mesh(sample("puck.ply"), o).outline.loops.at(0).points.size(), 51u);
  }
}

// --- degenerate slices, small meshes written by the test ----------------------------------

class MeshSlices : public TempFiles {};

// An octahedron of radius 10: the plane z = 0 holds four vertices and four edges.
const char* kOctahedron =
    "v 10 0 0\nv 0 10 0\nv -10 0 0\nv 0 -10 0\nv 0 0 10\nv 0 0 -10\n"
    "f 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\nf 2 1 6\nf 3 2 6\nf 4 3 6\nf 1 4 6\n";

TEST_F(MeshSlices, VerticesAndEdgesInThePlane) {
  const Drawing d = read_mesh(write("octahedron.obj", kOctahedron), {});
  ASSERT_EQ(d.outline.loops.size(), 1u);
  const auto f = figures(d);
  EXPECT_NEAR(f[0].area, 200, 1e-9);
  EXPECT_EQ(f[0].vertices, 4u);
  // The tips only touch the plane: nothing to cut.
  ReadOptions o;
  o.slice_z = 10;
  try {
    read_mesh(write("octahedron2.obj", kOctahedron), o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.reason(), "only touches the mesh"));
  }
}

// An L profile (x, z) extruded along y: base 100 x 10 high, step 40 wide up to z = 20.
std::string step_obj() {
  const double px[6] = {0, 100, 100, 40, 40, 0}, pz[6] = {0, 0, 10, 10, 20, 20};
  std::string s;
  for (double y : {0.0, 60.0})
    for (int i = 0; i < 6; ++i)
      s += "v " + std::to_string(px[i]) + " " + std::to_string(y) + " " + std::to_string(pz[i]) + "\n";
  // Walls: vertex i at y = 0 is i + 1, at y = 60 it is i + 7. Outward: the profile is ccw
  // in (x, z), seen from -y, so walls run (i, i+1) at y = 0 up to y = 60.
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    s += "f " + std::to_string(i + 1) + " " + std::to_string(i + 7) + " " + std::to_string(j + 7) +
         " " + std::to_string(j + 1) + "\n";
  }
  // End caps: a fan from the corner (0, 0), which sees the whole L.
  s += "f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 6\n";
  s += "f 7 9 8\nf 7 10 9\nf 7 11 10\nf 7 12 11\n";
  return s;
}

TEST_F(MeshSlices, TrianglesInThePlaneAreSkipped) {
  const std::string path = write("step.obj", step_obj());
  struct Case {
    double z, area;
  };
  // At z = 10 the base's top face lies in the plane; the plane counts as just below it.
  for (const Case& c : {Case{10, 6000}, Case{5, 6000}, Case{15, 2400}, Case{20, 2400}, Case{0, 6000}}) {
    SCOPED_TRACE("z = " + std::to_string(c.z));
    ReadOptions o;
    o.slice_z = c.z;
    const Drawing d = read_mesh(path, o);
    ASSERT_EQ(d.outline.loops.size(), 1u);
    EXPECT_NEAR(figures(d)[0].area, c.area, 1e-9);
    EXPECT_EQ(figures(d)[0].vertices, 4u);
  }
  ReadOptions o;
  o.mesh_outline = MeshOutline::Silhouette;
  const Drawing d = read_mesh(path, o);
  ASSERT_EQ(d.outline.loops.size(), 1u);
  EXPECT_NEAR(figures(d)[0].area, 6000, 1e-9);
  EXPECT_EQ(figures(d)[0].vertices, 4u);  // the collinear corner at x = 40 is merged away
}

TEST_F(MeshSlices, TwoObjectsAreTwoParts) {
  std::string s = "o a\n";
  auto box = [&](double x0, int base) {
    for (double z : {0.0, 5.0})
      for (double y : {0.0, 10.0})
        for (double x : {x0, x0 + 10})
          s += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : q)
      s += "f " + std::to_string(base + f[0]) + " " + std::to_string(base + f[1]) + " " +
           std::to_string(base + f[2]) + " " + std::to_string(base + f[3]) + "\n";
  };
  box(0, 1);
  s += "o b\n";
  box(20, 9);
  const Drawing d = read_mesh(write("two.obj", s), {});
  EXPECT_EQ(d.outline.loops.size(), 2u);
  EXPECT_EQ(d.outline.parts.size(), 2u);
  for (const auto& f : figures(d)) EXPECT_NEAR(f.area, 100, 1e-9);
}

TEST(MeshReader, PlacementsOfOneObject) {
  // A 20 x 10 bar placed as is and turned +90 degrees about z, moved 40 in x.
  const Drawing d = read_mesh(data("two_bars.3mf"), {});
  ASSERT_EQ(d.outline.loops.size(), 2u);
  EXPECT_EQ(d.outline.parts.size(), 2u);
  std::vector<BBox> boxes;
  for (const Loop& l : d.outline.loops) {
    EXPECT_NEAR(std::abs(geometry::signed_area(l.points)), 200, 1e-9);
    boxes.push_back(geometry::bounding_box(l.points));
  }
  std::sort(boxes.begin(), boxes.end(), [](const BBox& a, const BBox& b) { return a.xmin < b.xmin; });
  expect_box(boxes[0], 0, 0, 20, 10, 1e-9);
  expect_box(boxes[1], 30, 0, 40, 20, 1e-9);
  EXPECT_TRUE(Has(d.outline.loops[0].origin + d.outline.loops[1].origin, "placement 2"));
}

TEST_F(MeshSlices, OpenSheetHasASilhouetteButNoSection) {
  // One square, not a solid: flat, so no section; every triangle counts for the silhouette.
  const std::string path = write("sheet.obj", "v 0 0 3\nv 10 0 3\nv 10 10 3\nv 0 10 3\nf 4 3 2 1\n");
  try {
    read_mesh(path, {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.reason(), "flat"));
  }
  ReadOptions o;
  o.mesh_outline = MeshOutline::Silhouette;
  const Drawing d = read_mesh(path, o);
  ASSERT_EQ(d.outline.loops.size(), 1u);
  EXPECT_NEAR(figures(d)[0].area, 100, 1e-9);
  EXPECT_TRUE(AnyHas(d.warnings, "not closed"));
}

// --- units --------------------------------------------------------------------------------

TEST(MeshReader, UnitsScale) {
  ReadOptions o;
  o.units = "in";
  const Drawing d = read_mesh(sample("bracket.stl"), o);
  EXPECT_EQ(d.units, "in (--units)");
  EXPECT_EQ(d.mm_per_unit, 25.4);
  EXPECT_TRUE(AnyHas(d.warnings, "section at z = 152.4 mm"));
  expect_bracket(d, 25.4);
  // slice_z is in mm whatever the file's unit.
  o.slice_z = 300;  // 11.8 in: inside the plate
  expect_bracket(read_mesh(sample("bracket.stl"), o), 25.4);
  o.slice_z = 12;  // z range is 0 to 304.8 mm
  expect_bracket(read_mesh(sample("bracket.stl"), o), 25.4);

  o.units = "furlong";
  try {
    read_mesh(sample("bracket.stl"), o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.reason(), "furlong"));
  }
}

// --- a big mesh ---------------------------------------------------------------------------

// A closed cylinder r, height h, n segments, as binary STL (triangle fans on the caps).
std::string cylinder_stl(int n, double r, double h) {
  std::vector<std::array<float, 9>> tris;
  auto rim = [&](int i) {
    const double a = 2 * kPi * (i % n) / n;
    return std::array<float, 2>{static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))};
  };
  const float top = static_cast<float>(h);
  for (int i = 0; i < n; ++i) {
    const auto p = rim(i), q = rim(i + 1);
    tris.push_back({p[0], p[1], 0, q[0], q[1], 0, q[0], q[1], top});
    tris.push_back({p[0], p[1], 0, q[0], q[1], top, p[0], p[1], top});
    tris.push_back({0, 0, top, p[0], p[1], top, q[0], q[1], top});
    tris.push_back({0, 0, 0, q[0], q[1], 0, p[0], p[1], 0});
  }
  std::string out(80, ' ');
  out.replace(0, 14, "kerf test mesh");
  auto put = [&](const void* p, size_t size) { out.append(static_cast<const char*>(p), size); };
  const uint32_t count = static_cast<uint32_t>(tris.size());
  put(&count, 4);
  const float normal[3] = {0, 0, 0};  // readers recompute or ignore
  const uint16_t attribute = 0;
  for (const auto& t : tris) {
    put(normal, sizeof normal);
    put(t.data(), sizeof(float) * 9);
    put(&attribute, 2);
  }
  return out;
}

class MeshBig : public TempFiles {};

// Timings mean something only in an optimised build without sanitizers (ASan and UBSan make
// CGAL's union some 300 times slower).
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
constexpr bool kTimed = true;
#else
constexpr bool kTimed = false;
#endif

TEST_F(MeshBig, CylinderWith20000Segments) {
  const int n = 20000;
  const std::string path = write("cylinder.stl", cylinder_stl(n, 150, 10));
  const auto t0 = std::chrono::steady_clock::now();
  const Drawing d = read_mesh(path, {});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("section_seconds", std::to_string(seconds));
  ASSERT_EQ(d.outline.loops.size(), 1u);
  const auto f = figures(d);
  expect_rel(f[0].area, ngon_area(n, 150), kMeshFloatRelative);
  expect_rel(f[0].length, ngon_length(n, 150), kMeshFloatRelative);
  expect_box(f[0].box, -150, -150, 150, 150, kMeshFloatMm);
  // Rounded to floats, about 3 % of the rim vertices fall on the line through their
  // neighbours (the sagitta, 7e-6 mm, is below a float's spacing at 150 mm) and merge away.
  EXPECT_LE(f[0].vertices, static_cast<size_t>(n));
  EXPECT_GE(f[0].vertices, static_cast<size_t>(n * 0.9));
  if (kTimed) {
    EXPECT_LT(seconds, 10.0);  // about 0.3 s here (Release, 2 cores)
  }
}

TEST_F(MeshBig, SilhouetteOf4000Segments) {
  // 4000 up-facing cap triangles go into the union (the side walls have no projected area).
  const int n = 4000;
  const std::string path = write("cylinder.stl", cylinder_stl(n, 150, 10));
  ReadOptions o;
  o.mesh_outline = MeshOutline::Silhouette;
  const auto t0 = std::chrono::steady_clock::now();
  const Drawing d = read_mesh(path, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("silhouette_seconds", std::to_string(seconds));
  ASSERT_EQ(d.outline.loops.size(), 1u);
  expect_rel(figures(d)[0].area, ngon_area(n, 150), kMeshFloatRelative);
  if (kTimed) {
    EXPECT_LT(seconds, 10.0);  // about 0.2 s here (Release, 2 cores)
  }
}

// --- bad input ----------------------------------------------------------------------------

class MeshBad : public TempFiles {};

// Reads `path`, expects an InputError naming it, returns the reason; nothing may be printed.
std::string reason_for(const std::string& path, const ReadOptions& o = {}) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  std::string reason;
  try {
    read_mesh(path, o);
    ADD_FAILURE() << path << ": expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_TRUE(Has(std::string(e.what()), path));
    reason = e.reason();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "") << path;
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << path;
  return reason;
}

TEST_F(MeshBad, MissingFile) { EXPECT_EQ(reason_for(data("no_such_file.stl")), "no such file"); }

TEST_F(MeshBad, UnreadableFormats) {
  // Binary STL whose triangle count does not match its size: refused before assimp.
  EXPECT_TRUE(Has(reason_for(data("garbage.stl")), "triangles (92697981884 bytes), but the file has 1000 bytes"));
  EXPECT_TRUE(Has(reason_for(data("truncated.stl")), "declares 12 triangles (684 bytes), but the file has 354 bytes"));
  EXPECT_TRUE(Has(reason_for(write("notes.kerfx", "not a mesh at all\n")), "assimp cannot read it: "));
}

TEST_F(MeshBad, EmptyObj) {
  EXPECT_TRUE(Has(reason_for(data("empty.obj")), "no triangles"));
  EXPECT_EQ(reason_for(write("zero.obj", "")), "the file is empty");
}

TEST_F(MeshBad, NonWatertightSection) {
  // The cube 0..10 without one y = 0 wall triangle through z = 5: the section stays open
  // between (5, 0) and (10, 0), where the missing triangle would have cut.
  const std::string r = reason_for(data("open.obj"));
  EXPECT_TRUE(Has(r, "section at z = 5 mm"));
  EXPECT_TRUE(Has(r, "open chain"));
  EXPECT_TRUE(Has(r, "face"));
  EXPECT_TRUE(Has(r, "(10, 0) mm"));
  EXPECT_TRUE(Has(r, "(5, 0) mm"));
}

TEST_F(MeshBad, NanVertex) {
  ::testing::internal::CaptureStderr();
  std::string where;
  try {
    read_mesh(data("nan.obj"), {});
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.reason(), "not a finite number: (10, nan, 10)"));
    where = e.where();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(Has(where, "mesh 0 'cube'"));
}

TEST_F(MeshBad, SlicePlaneMissesTheMesh) {
  for (double z : {-0.5, 12.5}) {
    ReadOptions o;
    o.slice_z = z;
    const std::string r = reason_for(sample("bracket.stl"), o);
    EXPECT_TRUE(Has(r, "misses the mesh"));
    EXPECT_TRUE(Has(r, "z range is 0 mm to 12 mm"));
  }
}

// --- the CGAL union on its own ------------------------------------------------------------

TEST(PolygonUnion, OverlapsHolesAndFilters) {
  using geometry::cgal::union_boundaries;
  using geometry::cgal::UnionInput;
  // Two overlapping squares, one of them clockwise: an 8-corner outline.
  const Polyline a = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Polyline b = {{5, 5}, {5, 15}, {15, 15}, {15, 5}};
  auto rings = union_boundaries({a, b});
  ASSERT_EQ(rings.size(), 1u);
  EXPECT_EQ(rings[0].size(), 8u);
  EXPECT_DOUBLE_EQ(geometry::signed_area(rings[0]), 175);
  // Only counter-clockwise ones: b is dropped.
  rings = union_boundaries({a, b}, UnionInput::CounterClockwise);
  ASSERT_EQ(rings.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::signed_area(rings[0]), 100);
  // A frame of four bars: outer boundary and a clockwise hole, collinear joints merged.
  const std::vector<Polyline> frame = {{{0, 0}, {30, 0}, {30, 10}, {0, 10}},
                                       {{0, 20}, {30, 20}, {30, 30}, {0, 30}},
                                       {{0, 0}, {10, 0}, {10, 30}, {0, 30}},
                                       {{20, 0}, {30, 0}, {30, 30}, {20, 30}}};
  rings = union_boundaries(frame);
  ASSERT_EQ(rings.size(), 2u);
  std::sort(rings.begin(), rings.end(), [](const auto& x, const auto& y) {
    return geometry::signed_area(x) > geometry::signed_area(y);
  });
  EXPECT_DOUBLE_EQ(geometry::signed_area(rings[0]), 900);
  EXPECT_DOUBLE_EQ(geometry::signed_area(rings[1]), -100);
  EXPECT_EQ(rings[0].size(), 4u);
  EXPECT_EQ(rings[1].size(), 4u);
  // Zero-area input is skipped; a bow tie is refused.
  EXPECT_TRUE(union_boundaries({{{0, 0}, {1, 1}, {2, 2}}}).empty());
  EXPECT_THROW(union_boundaries({{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}), std::invalid_argument);
}

}  // namespace
}  // namespace kerf::formats
