// The readers' limits (docs/formats.md, Limits): past each, one clear error before the memory
// is spent. Big inputs are sparse files or a count just past the limit, never gigabytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "formats/readers.hpp"
#include "formats/size_limit.hpp"
#include "geometry/flatten.hpp"
#include "geometry/point_budget.hpp"

namespace kerf::formats {
namespace {

namespace fs = std::filesystem;

class Limits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kerf-limits-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A sparse file of `bytes` that starts with `head`: no disk space, a real size.
  std::string sparse(const std::string& name, const std::string& head, std::uintmax_t bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << head;
    fs::resize_file(path, bytes);
    return path;
  }

  std::string message(const std::string& path, const ReadOptions& options = ReadOptions{}) {
    try {
      read_drawing(path, options);
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  fs::path dir_;
};

constexpr std::uintmax_t kTwoGigabytes = std::uintmax_t{2} << 30;

TEST_F(Limits, ATwoGigabyteDxfIsRefusedBeforeItIsRead) {
  const std::string p = sparse("big.dxf", "  0\nSECTION\n", kTwoGigabytes);
  EXPECT_EQ(message(p), p + ": the file is larger than 1 GiB");
}

TEST_F(Limits, ATwoGigabyteSvgIsRefusedBeforeItIsRead) {
  const std::string p = sparse("big.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\">", kTwoGigabytes);
  EXPECT_EQ(message(p), p + ": the file is 2.0 GiB, over the 256 MiB limit for SVG drawings");
}

TEST_F(Limits, ATwoGigabyteMeshIsRefusedBeforeItIsRead) {
  const std::string p = sparse("big.stl", "solid big\n", kTwoGigabytes);
  EXPECT_EQ(message(p), p + ": the file is 2.0 GiB, over the 1.0 GiB limit for meshes");
}

TEST_F(Limits, ADxfPastTwoMillionEntitiesIsRefusedWhileScanning) {
  // 2·10^6 + 1 POINT entities in 20 MB: the count, not the size, is what is refused.
  const std::string path = (dir_ / "many.dxf").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << "  0\nSECTION\n  2\nENTITIES\n";
    for (int i = 0; i < 2'000'001; ++i) out << "  0\nPOINT\n";
    out << "  0\nENDSEC\n  0\nEOF\n";
  }
  const std::string m = message(path);
  EXPECT_NE(m.find("more than 2000000 entities and table records (kerf's limit)"), std::string::npos) << m;
}

TEST_F(Limits, SizeLimitPassesFilesUnderIt) {
  const std::string p = sparse("small.svg", "<svg/>", 1000);
  EXPECT_NO_THROW(refuse_larger_than(p, kMaxSvgBytes, "SVG drawings"));
  EXPECT_NO_THROW(refuse_larger_than((dir_ / "missing.svg").string(), kMaxSvgBytes, "SVG drawings"));
}

// --- the points limit (geometry/point_budget.hpp) ------------------------------------------

using geometry::PointBudget;
using geometry::PointLimitError;

const std::string kLimitReason = "the drawing flattens to more than " +
                                 std::to_string(geometry::kMaxDrawingPoints) +
                                 " points at this chord tolerance (kerf's limit)";

TEST(PointBudget, CountsUpToItsLimitAndRefusesPastIt) {
  PointBudget b(10);
  b.take(4);
  b.take(6);
  EXPECT_EQ(b.used(), 10u);
  EXPECT_THROW(b.take(1), PointLimitError);
  EXPECT_EQ(b.used(), 10u) << "a refused take counts nothing";
  PointBudget c(10);
  EXPECT_THROW(c.take(std::nan("")), PointLimitError);
  EXPECT_THROW(c.take(1e300), PointLimitError);
  EXPECT_THROW(c.take(-1), PointLimitError);
  EXPECT_TRUE(c.fits(10));
  EXPECT_FALSE(c.fits(11));
}

TEST(PointBudget, FlatteningIsRefusedBeforeItStoresAnything) {
  // A cubic needing ~5.5*10^5 points against a budget of 1000: refused with nothing taken.
  PointBudget b(1000);
  b.take(10);
  EXPECT_THROW(geometry::flatten_cubic({0, 0}, {1e6, 1e6}, {-1e6, 1e6}, {0, 0}, 1e-5, b), PointLimitError);
  EXPECT_EQ(b.used(), 10u);
  // Under the budget the points returned are the points counted.
  const geometry::Polyline arc = geometry::flatten_arc({0, 0}, 100, 0, 3, 0.01, b);
  EXPECT_EQ(b.used(), 10u + arc.size());
  // A spline counts as it refines.
  PointBudget tight(5);
  const double knots[] = {0, 0, 0, 1, 1, 1};
  const geometry::Point control[] = {{0, 0}, {1000, 2000}, {2000, 0}};
  EXPECT_THROW(geometry::flatten_nurbs(2, knots, control, {}, 0.001, tight), PointLimitError);
}

TEST(PointBudget, ACurveNoLongerClampsItsSegmentsBeyondTheTolerance) {
  // Without a budget argument a call has the drawing's limit of its own: a circle that needs
  // more points is refused, not flattened into 2^20 chords far outside the tolerance.
  EXPECT_THROW(geometry::flatten_arc({0, 0}, 1e8, 0, 6.3, 1e-5), PointLimitError);
}

TEST_F(Limits, SvgCurvesPastThePointsLimitAreRefusedNamingTheElement) {
  // One 1 KB file: twenty cubics 10^6 mm across, ~7.8*10^6 points at this tolerance.
  const std::string p = std::string(KERF_SOURCE_DIR) + "/tests/bad/svg/huge_cubics.svg";
  ReadOptions fine;
  fine.tol.chord = 1e-5;
  EXPECT_EQ(message(p, fine), p + ": <path> at line 1: " + kLimitReason);
}

TEST_F(Limits, SvgLinesAndUseCopiesCountToo) {
  const std::string p = write("copies.svg",
                              "<svg xmlns=\"http://www.w3.org/2000/svg\" "
                              "xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"100mm\" height=\"100mm\" "
                              "viewBox=\"0 0 100 100\">\n"
                              "<path id=\"p\" d=\"M 0 0 L 10 0 L 10 10 L 0 10 Z\"/>\n"
                              "<use xlink:href=\"#p\" x=\"20\"/>\n<use xlink:href=\"#p\" x=\"40\"/>\n</svg>\n");
  ReadOptions o;
  o.max_points = 12;  // four points a square drawn three times
  EXPECT_EQ(message(p, o), "accepted");
  o.max_points = 11;
  const std::string m = message(p, o);
  EXPECT_NE(m.find("<path id=\"p\"> at line 2: the drawing flattens to more than 11 points"), std::string::npos)
      << m;
}

TEST_F(Limits, DxfEntitiesCountAgainstOneBudget) {
  const std::string p = std::string(KERF_SOURCE_DIR) + "/tests/bad/dxf/huge_circle.dxf";
  ReadOptions fine;
  fine.tol.chord = 1e-5;
  EXPECT_EQ(message(p, fine), p + ": CIRCLE (line 7) on layer CUT: " + kLimitReason);
  // A square of four LINEs counts four points, one a LINE as for a polyline's vertices (the
  // chain shares the other ends): a limit of three refuses its last LINE.
  const std::string square = write("square.dxf",
                                   "  0\nSECTION\n  2\nENTITIES\n"
                                   "  0\nLINE\n  8\nCUT\n 10\n0\n 20\n0\n 11\n10\n 21\n0\n"
                                   "  0\nLINE\n  8\nCUT\n 10\n10\n 20\n0\n 11\n10\n 21\n10\n"
                                   "  0\nLINE\n  8\nCUT\n 10\n10\n 20\n10\n 11\n0\n 21\n10\n"
                                   "  0\nLINE\n  8\nCUT\n 10\n0\n 20\n10\n 11\n0\n 21\n0\n"
                                   "  0\nENDSEC\n  0\nEOF\n");
  ReadOptions o;
  o.max_points = 4;
  EXPECT_EQ(message(square, o), "accepted");
  o.max_points = 3;
  const std::string m = message(square, o);
  EXPECT_NE(m.find("LINE (line 41) on layer CUT: the drawing flattens to more than 3 points"), std::string::npos)
      << m;
}

TEST_F(Limits, MeshSectionsAndSilhouettesCountAgainstTheBudget) {
  const std::string p = std::string(KERF_SOURCE_DIR) + "/samples/wedge.stl";
  ReadOptions o;
  o.max_points = 2;
  std::string m = message(p, o);
  EXPECT_NE(m.find(": the section has more than 2 points (kerf's limit)"), std::string::npos) << m;
  EXPECT_NE(m.find(" face "), std::string::npos) << "names the face: " << m;
  o.mesh_outline = MeshOutline::Silhouette;
  m = message(p, o);
  EXPECT_NE(m.find(": the silhouette unites more than 2 triangle corners (kerf's limit)"), std::string::npos) << m;
  o.max_points = geometry::kMaxDrawingPoints;
  EXPECT_EQ(message(p, o), "accepted");
}

}  // namespace
}  // namespace kerf::formats
