// Fit-point splines as CAD programs draw them: kerf's curve against ezdxf's
// fit_points_to_cad_cv on random splines, open and closed, with and without end tangents,
// within 0.01 mm both ways (every kerf vertex near ezdxf's curve, every ezdxf point near
// kerf's polyline). Closed ones are read end to end from DXF files that ezdxf wrote.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "formats/readers.hpp"
#include "geometry/cgal/segment_tree.hpp"
#include "geometry/fit_spline.hpp"
#include "geometry/flatten.hpp"
#include "tests/support/process.hpp"

namespace kerf::formats {
namespace {

namespace fs = std::filesystem;
using geometry::Point;
using geometry::Polyline;

// The bound: kerf's curve within 0.01 mm of the CAD program's.
constexpr double kMatchMm = 0.01;
constexpr int kSplines = 24;

Polyline points_of(const nlohmann::json& j) {
  Polyline p;
  for (const auto& q : j) p.push_back({q[0].get<double>(), q[1].get<double>()});
  return p;
}

// Largest distance from a point of `from` to the polyline `to`.
double one_way(const Polyline& from, const Polyline& to, bool to_closed) {
  std::vector<geometry::cgal::Segment> edges;
  for (size_t i = 0; i + 1 < to.size(); ++i) edges.push_back({to[i], to[i + 1]});
  if (to_closed) edges.push_back({to.back(), to.front()});
  const geometry::cgal::SegmentTree tree(std::move(edges));
  double worst = 0;
  for (Point p : from) worst = std::max(worst, tree.nearest(p).distance);
  return worst;
}

class FitSpline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(KERF_BINARY_DIR) / "fit_spline_test";
    fs::create_directories(dir_);
    const auto r = test::run_process(std::string(KERF_PYTHON) + " " + KERF_SOURCE_DIR +
                                     "/tests/formats/fit_spline_oracle.py " + dir_.string() + " " +
                                     std::to_string(kSplines) + " 14");
    ASSERT_EQ(r.status, 0) << r.out;
    std::ifstream(dir_ / "oracle.json") >> cases_;
  }
  static inline fs::path dir_;
  static inline nlohmann::json cases_;
};

TEST_F(FitSpline, MatchesEzdxfWithinAHundredthOfAMillimetre) {
  ASSERT_EQ(cases_.size(), static_cast<size_t>(kSplines));
  int closed = 0, with_tangents = 0;
  for (size_t i = 0; i < cases_.size(); ++i) {
    const nlohmann::json& c = cases_[i];
    SCOPED_TRACE("spline " + std::to_string(i));
    const Polyline fit = points_of(c["fit"]), reference = points_of(c["reference"]);
    std::optional<Point> t0, t1;
    if (!c["tangents"].is_null()) {
      const Polyline t = points_of(c["tangents"]);
      t0 = t[0];
      t1 = t[1];
      ++with_tangents;
    }
    const geometry::CubicBSpline s = geometry::cad_fit_spline(fit, t0, t1);
    const Polyline ours = geometry::flatten_nurbs(3, s.knots, s.control, {}, 0.001);
    EXPECT_LT(one_way(ours, reference, false), kMatchMm);
    EXPECT_LT(one_way(reference, ours, false), kMatchMm);
    if (!c.contains("dxf")) continue;
    ++closed;
    ReadOptions fine;  // chords within half the bound, so the curve's own error shows
    fine.tol.chord = 0.5 * kMatchMm;
    const Drawing d = read_dxf(c["dxf"].get<std::string>(), fine);
    ASSERT_EQ(d.outline.loops.size(), 1u);
    const Polyline& loop = d.outline.loops[0].points;
    EXPECT_LT(one_way(loop, reference, true), kMatchMm);
    EXPECT_LT(one_way(reference, loop, true), kMatchMm);
  }
  EXPECT_GE(closed, 10);
  EXPECT_GE(with_tangents, 5);
}

TEST(FitSplineRule, TwoPointsAreTheirChord) {
  const Polyline fit{{0, 0}, {30, 40}};
  const geometry::CubicBSpline s = geometry::cad_fit_spline(fit, std::nullopt, std::nullopt);
  for (Point p : geometry::flatten_nurbs(3, s.knots, s.control, {}, 0.001))
    EXPECT_NEAR(p.x * 40 - p.y * 30, 0, 1e-9);
  EXPECT_THROW(geometry::cad_fit_spline(Polyline{{1, 1}, {1, 1}}, std::nullopt, std::nullopt),
               std::invalid_argument);
}

}  // namespace
}  // namespace kerf::formats
