// Crossings far below the join tolerance are repaired, not refused: the cardioid (cusp at
// (300, 0) mm) written as a polygon with 3 to 9 decimals, 500 to 20000 vertices and several
// start points reads as one simple loop within 0.01 mm of the curve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "formats/readers.hpp"

namespace kerf::formats {
namespace {

namespace fs = std::filesystem;
constexpr double kA = 300.0;  // the cardioid's size: cusp at (A, 0), polar r = 2A(1 - cos t)
constexpr double kCurveMm = 0.01;

// The cardioid as an SVG polygon, vertices at equal parameter steps, starting at vertex
// `start`, coordinates printed with `decimals` decimals.
std::string cardioid_svg(int vertices, int decimals, int start) {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1400mm\" height=\"1400mm\" "
       "viewBox=\"-1000 -700 1400 1400\">\n<polygon fill=\"none\" stroke=\"black\" points=\"";
  s.setf(std::ios::fixed);
  s.precision(decimals);
  for (int k = 0; k < vertices; ++k) {
    const double t = 2 * std::numbers::pi * ((k + start) % vertices) / vertices;
    s << kA * (2 * std::cos(t) - std::cos(2 * t)) << "," << kA * (2 * std::sin(t) - std::sin(2 * t)) << " ";
  }
  s << "\"/>\n</svg>\n";
  return s.str();
}

geometry::Point curve(double t) {
  return {kA * (2 * std::cos(t) - std::cos(2 * t)), kA * (2 * std::sin(t) - std::sin(2 * t))};
}

// Nearest distance from p to the curve for t in [lo, hi], where it has one minimum.
double nearest_on(geometry::Point p, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 100; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (geometry::distance(p, curve(a)) < geometry::distance(p, curve(b))) hi = b;
    else lo = a;
  }
  return geometry::distance(p, curve(0.5 * (lo + hi)));
}

// An upper bound on the distance from p to the curve. Far from the cusp: along the ray from
// the cusp (r = 2A(1 - cos t) in polar form about it). Near it, where the curve runs almost
// along that ray, a search on each branch.
double curve_error(geometry::Point p) {
  const double dx = p.x - kA, dy = p.y;
  const double t = std::atan2(dy, dx);
  const double radial = std::abs(std::hypot(dx, dy) - 2 * kA * (1 - std::cos(t)));
  if (std::hypot(dx, dy) > 5.0) return radial;
  return std::min({radial, nearest_on(p, 0, 0.3), nearest_on(p, -0.3, 0)});
}

TEST(LoopRepair, CardioidAtEveryPrecisionReadsAsOneLoop) {
  const fs::path dir = fs::path(KERF_BINARY_DIR) / "loop_repair_test";
  fs::create_directories(dir);
  int snapped = 0;
  for (int vertices : {500, 4000, 8000, 20000})
    for (int decimals = 3; decimals <= 9; ++decimals)
      for (int start : {0, 1, vertices / 3, vertices - 1}) {
        const fs::path file = dir / ("cardioid_" + std::to_string(vertices) + "_" + std::to_string(decimals) +
                                     "_" + std::to_string(start) + ".svg");
        std::ofstream(file) << cardioid_svg(vertices, decimals, start);
        SCOPED_TRACE(file.string());
        Drawing d;
        ASSERT_NO_THROW(d = read_svg(file.string(), {}));
        ASSERT_EQ(d.outline.loops.size(), 1u);
        double worst = 0;
        for (geometry::Point p : d.outline.loops[0].points) worst = std::max(worst, curve_error(p));
        EXPECT_LT(worst, kCurveMm);
        for (const std::string& w : d.warnings) snapped += w.find("snapped") != std::string::npos;
        fs::remove(file);
      }
  // Some of these do cross at the cusp (5 decimals at 4000 and 8000 vertices did).
  EXPECT_GT(snapped, 0);
}

}  // namespace
}  // namespace kerf::formats
