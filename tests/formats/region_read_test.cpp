// Drawings read as the region they show (geometry/region.hpp through every reader): SVG
// fill rules and painting by element, unfilled shapes as line art, crossing loops united,
// --loops as-drawn keeping the strict reading, --open-chains skip, mesh section messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "formats/readers.hpp"
#include "geometry/ring.hpp"

namespace kerf::formats {
namespace {

namespace fs = std::filesystem;

std::string data(const std::string& rel) { return std::string(KERF_SOURCE_DIR) + "/tests/data/" + rel; }

std::string write_svg(const std::string& name, const std::string& body) {
  const fs::path dir = fs::path(KERF_BINARY_DIR) / "region_read_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" height=\"100mm\" "
                      "viewBox=\"0 0 100 100\">\n"
                   << body << "\n</svg>\n";
  return p.string();
}

double filled_area(const Drawing& d) {
  double a = 0;
  for (const geometry::Loop& l : d.outline.loops) a += geometry::signed_area(l.points);
  return a;
}

bool has_warning(const Drawing& d, const std::string& needle) {
  for (const std::string& w : d.warnings)
    if (w.find(needle) != std::string::npos) return true;
  return false;
}

ReadOptions as_drawn() {
  ReadOptions o;
  o.loops = geometry::LoopMode::AsDrawn;
  return o;
}

ReadOptions skip_open() {
  ReadOptions o;
  o.open_chains = OpenChains::Skip;
  return o;
}

std::string error_of(const std::string& path, const ReadOptions& options) {
  try {
    read_drawing(path, options);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " was read";
  return {};
}

TEST(RegionRead, SvgFillRules) {
  // Two same-direction squares in one path: nonzero fills both, evenodd leaves a hole.
  const std::string d = "M 0 0 H 80 V 80 H 0 Z M 20 20 H 60 V 60 H 20 Z";
  const Drawing nonzero = read_svg(write_svg("nonzero.svg", "<path d=\"" + d + "\"/>"), {});
  EXPECT_EQ(nonzero.outline.loops.size(), 1u);
  EXPECT_NEAR(filled_area(nonzero), 6400, 1e-6);
  const Drawing evenodd =
      read_svg(write_svg("evenodd.svg", "<g style=\"fill-rule:evenodd\"><path d=\"" + d + "\"/></g>"), {});
  EXPECT_EQ(evenodd.outline.loops.size(), 2u);
  EXPECT_NEAR(filled_area(evenodd), 6400 - 1600, 1e-6);
  // Unfilled, the inner square is a hole by depth, as in a DXF.
  const Drawing line_art = read_svg(write_svg("none.svg", "<path fill=\"none\" stroke=\"black\" d=\"" + d + "\"/>"), {});
  EXPECT_NEAR(filled_area(line_art), 6400 - 1600, 1e-6);
}

TEST(RegionRead, StackedShapesUnite) {
  // Overlapping rectangles as a designer stacks them: one part; as-drawn refuses them.
  const std::string path = write_svg("stack.svg", R"(<rect id="a" x="0" y="0" width="60" height="20"/>
      <rect id="b" x="40" y="0" width="20" height="70"/>
      <circle id="c" cx="60" cy="70" r="15"/>)");
  const Drawing d = read_svg(path, {});
  EXPECT_EQ(d.outline.parts.size(), 1u);
  EXPECT_TRUE(has_warning(d, "merged")) << ::testing::PrintToString(d.warnings);
  const std::string msg = error_of(path, as_drawn());
  EXPECT_NE(msg.find("crosses or touches"), std::string::npos) << msg;
}

TEST(RegionRead, WhiteOnBlackIsNotAHole) {
  // A filled square on top of another filled element's hole fills it (painting order).
  const Drawing d = read_svg(write_svg("patch.svg", R"(<path fill-rule="evenodd" d="M 0 0 H 80 V 80 H 0 Z M 20 20 H 60 V 60 H 20 Z"/>
      <rect x="30" y="30" width="10" height="10"/>)"), {});
  EXPECT_NEAR(filled_area(d), 6400 - 1600 + 100, 1e-6);
}

TEST(RegionRead, ShippedBadFilesThatNowRead) {
  // A filled open subpath is filled as if closed; the filled bow tie is two triangles.
  const Drawing open = read_drawing(data("svg/open_subpath.svg"), {});
  EXPECT_EQ(open.outline.loops.size(), 2u);
  const Drawing bowtie = read_drawing(data("svg/self_intersecting.svg"), {});
  EXPECT_EQ(bowtie.outline.parts.size(), 2u);
  EXPECT_NEAR(filled_area(bowtie), 2 * 2500 * (25.4 / 25.4), 0.01);
}

TEST(RegionRead, OpenChainsSkipped) {
  // Default: refused with the ends. Skip: no closed loop left in this file, so still an error,
  // but with the warning-free reason that nothing closed remains.
  const std::string dxf = data("dxf/open_chain.dxf");
  EXPECT_NE(error_of(dxf, {}).find("open chain"), std::string::npos);
  EXPECT_NE(error_of(dxf, skip_open()).find("no closed outline"), std::string::npos);
  // An outline beside a stray open line: planned, one warning naming both ends.
  const std::string svg = write_svg("stray.svg", R"(<g fill="none" stroke="black">
      <rect x="10" y="10" width="50" height="50"/><path d="M 70 10 L 90 40"/></g>)");
  EXPECT_NE(error_of(svg, {}).find("open subpath"), std::string::npos);
  const Drawing d = read_svg(svg, skip_open());
  EXPECT_EQ(d.outline.loops.size(), 1u);
  ASSERT_TRUE(has_warning(d, "skipped open chain from")) << ::testing::PrintToString(d.warnings);
  EXPECT_TRUE(has_warning(d, "(70, -10) mm")) << ::testing::PrintToString(d.warnings);
  EXPECT_TRUE(has_warning(d, "(90, -40) mm")) << ::testing::PrintToString(d.warnings);
}

TEST(RegionRead, MeshSectionMessages) {
  // The open cube: its 5 mm gap is wider than the gap closed, so refused, naming the mesh
  // as not watertight and pointing at the silhouette; skipped, nothing closed remains.
  const std::string msg = error_of(data("mesh/open.obj"), {});
  EXPECT_NE(msg.find("not watertight"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--mesh-outline silhouette"), std::string::npos) << msg;
  ReadOptions silhouette;
  silhouette.mesh_outline = MeshOutline::Silhouette;
  EXPECT_NO_THROW(read_drawing(data("mesh/open.obj"), silhouette));
}

}  // namespace
}  // namespace kerf::formats
