// Marks closer than a gap share one (exporters/report_ink.hpp, cluster_points): the cells
// that find a point's group must give the groups that trying every group in order gives.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "exporters/report_ink.hpp"

namespace kerf::test {
namespace {

namespace d = exporters::detail;
using geometry::Point;

// The definition: each point joins the first group whose first point is within gap.
std::vector<std::vector<size_t>> by_scan(const std::vector<std::optional<Point>>& pts, double gap) {
  std::vector<std::vector<size_t>> groups;
  std::vector<Point> centre;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i]) continue;
    size_t k = 0;
    while (k < groups.size() && geometry::distance(centre[k], *pts[i]) > gap) ++k;
    if (k == groups.size()) {
      groups.emplace_back();
      centre.push_back(*pts[i]);
    }
    groups[k].push_back(i);
  }
  return groups;
}

// Random points in a few sizes of field (dense: many joins; sparse: few), points on a grid
// of the gap (distances of exactly gap, cell borders), far and missing points.
TEST(ReportCluster, CellsGiveTheGroupsOfTryingEveryGroup) {
  std::mt19937 rng(7);
  for (double field : {30.0, 200.0, 5000.0})
    for (double gap : {12.0, 24.0}) {
      std::uniform_real_distribution<double> u(-field, field);
      std::vector<std::optional<Point>> pts;
      for (int i = 0; i < 1500; ++i) {
        if (i % 97 == 0) pts.push_back(std::nullopt);
        else if (i % 5 == 0) pts.push_back(Point{gap * std::round(u(rng) / gap), gap * std::round(u(rng) / gap)});
        else if (i % 211 == 0) pts.push_back(Point{1e18 * (i % 2 ? 1 : -1), u(rng)});
        else pts.push_back(Point{u(rng), u(rng)});
      }
      const auto want = by_scan(pts, gap);
      EXPECT_EQ(d::cluster_points(pts, gap), want) << "field " << field << ", gap " << gap;
      EXPECT_LT(want.size(), pts.size());  // some points did join a group
    }
}

// A position that is not finite takes the plain scan, whose comparisons decide it.
TEST(ReportCluster, NotFinitePositionsGroupAsTheScanGroupsThem) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::optional<Point>> pts{Point{0, 0}, Point{nan, 1}, Point{5, 5}, Point{inf, 0},
                                              Point{inf, 3}, Point{100, 100}, Point{101, 100}};
  EXPECT_EQ(d::cluster_points(pts, 12.0), by_scan(pts, 12.0));
}

}  // namespace
}  // namespace kerf::test
