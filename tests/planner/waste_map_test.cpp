// WasteMap's fast paths give the answers of the plain tests they shortcut: the probes of a
// path (points_in_waste: middle first, skipped inside known waste discs) against one depth
// query per point, and path_in_waste against sampling the whole path and testing every chord;
// the depth grid's bounds hold the exact depth.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/outline.hpp"
#include "planner/depth_grid.hpp"
#include "planner/waste_map.hpp"
#include "tests/planner/slotted_plate.hpp"

using namespace kerf;
using kerf::test::slotted_plate_with_hole;
using geometry::Point;
using geometry::Pose;

namespace {

// Random Dubins paths around and across the plate, with Rmin between 20 and 150 mm.
std::vector<planner::DubinsPath> random_paths(size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> xy(-200.0, 800.0), heading(-std::numbers::pi, std::numbers::pi),
      rho(20.0, 150.0);
  std::vector<planner::DubinsPath> out;
  for (size_t i = 0; i < n; ++i)
    out.push_back(planner::shortest_dubins({{xy(rng), xy(rng)}, heading(rng)}, {{xy(rng), xy(rng)}, heading(rng)}, rho(rng)));
  return out;
}

// The plain path test: the coarse probes by depth, then every chord of the fine sampling
// with the segment test (what path_in_waste must answer, however it skips).
bool in_waste_by_every_chord(const planner::WasteMap& waste, const planner::DubinsPath& path) {
  for (const Pose& x : planner::sample(path, std::max(path.length / 32.0, 1.0)))
    if (waste.depth(x.p) > waste.tolerance()) return false;
  const std::vector<Pose> fine = planner::sample(path, 50.0, 0.5 * waste.tolerance());
  for (size_t k = 1; k < fine.size(); ++k)
    if (!waste.segment_in_waste(fine[k - 1].p, fine[k].p)) return false;
  return true;
}

}  // namespace

TEST(WasteMap, ProbesAnswerAsOneQueryPerPoint) {
  const planner::WasteMap waste(slotted_plate_with_hole(), 0.02);
  size_t in = 0, out = 0;
  for (const planner::DubinsPath& p : random_paths(400, 5)) {
    const std::vector<Pose> probes = planner::sample(p, 10.0);
    bool plain = true;
    for (const Pose& q : probes) plain = plain && waste.depth(q.p) <= waste.tolerance();
    ASSERT_EQ(waste.points_in_waste(probes), plain);
    (plain ? in : out) += 1;
  }
  EXPECT_GT(in, 20u);  // both answers occur
  EXPECT_GT(out, 20u);
}

TEST(WasteMap, PathTestAnswersAsTestingEveryChord) {
  const planner::WasteMap waste(slotted_plate_with_hole(), 0.02);
  size_t in = 0;
  for (const planner::DubinsPath& p : random_paths(400, 6)) {
    // Short paths so that many stay in waste; the plain test: every chord of the fine
    // sampling with the segment test, after the same coarse probes.
    const planner::DubinsPath q = planner::shortest_dubins(p.start, {p.start.p + 0.3 * (p.end.p - p.start.p), p.end.theta}, p.rho);
    const bool plain = in_waste_by_every_chord(waste, q);
    ASSERT_EQ(waste.path_in_waste(q), plain);
    in += plain ? 1 : 0;
  }
  EXPECT_GT(in, 20u);
  EXPECT_LT(in, 380u);
}

// Whole paths across the plate: long stretches in open waste, whose poses the clearance
// discs skip by arc length without making them. The same answer as every chord.
TEST(WasteMap, LongPathTestAnswersAsTestingEveryChord) {
  const planner::WasteMap waste(slotted_plate_with_hole(), 0.02);
  size_t in = 0;
  for (const planner::DubinsPath& p : random_paths(300, 9)) {
    const bool plain = in_waste_by_every_chord(waste, p);
    ASSERT_EQ(waste.path_in_waste(p), plain);
    in += plain ? 1 : 0;
  }
  EXPECT_GT(in, 10u);  // both answers occur
  EXPECT_LT(in, 290u);
}

TEST(WasteMap, GridBoundsHoldTheExactDepth) {
  const planner::WasteMap waste(slotted_plate_with_hole(), 0.02);
  planner::DepthGrid grid, finest;
  size_t queries = 0, decided = 0;
  auto exact = [&](Point c) {
    ++queries;
    return waste.depth(c);
  };
  auto uncounted = [&](Point c) { return waste.depth(c); };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xy(-100.0, 700.0);
  const double tol = waste.tolerance();
  for (int i = 0; i < 20000; ++i) {
    const Point q{xy(rng), xy(rng)};
    const double d = waste.depth(q);
    // Down to the finest level, and stopping where the threshold is left out.
    const planner::DepthGrid::Bound fine = finest.bound(q, -INFINITY, INFINITY, uncounted);
    ASSERT_LE(fine.lo, d + 1e-9);
    ASSERT_GE(fine.hi, d - 1e-9);
    const planner::DepthGrid::Bound b = grid.bound(q, tol, tol, exact);
    ASSERT_LE(b.lo, d + 1e-9);
    ASSERT_GE(b.hi, d - 1e-9);
    if (b.hi < tol || b.lo > tol) ++decided;
  }
  // Most probes of an 800 mm square are decided by cells, with far fewer exact depths.
  EXPECT_GT(decided, 15000u);
  EXPECT_LT(queries, 10000u);
}

// Polylines that run along the slot's side a few hundredths of a mm off it, where a point's
// clearance disc holds no chord and chords are tested from ends known to be in waste: the
// same answer as testing every chord.
TEST(WasteMap, PolylineAlongTheBoundaryAnswersAsTestingEveryChord) {
  const planner::WasteMap waste(slotted_plate_with_hole(), 0.02);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> offset(0.0, 0.2), dip(-0.05, 0.0), unit(0.0, 1.0);
  size_t in = 0, total = 0;
  for (int run = 0; run < 300; ++run) {
    // Along x = 270 (material at x < 270), now and then dipping for three points into
    // material, within tol or past it: a chord from a point within tol to one past it
    // meets no edge, and only its own test finds it leaving the waste.
    const double base = offset(rng), dip_chance = 0.01 * unit(rng);
    std::vector<Point> pts;
    int dipping = 0;
    for (int k = 0; k < 250; ++k) {
      if (dipping == 0 && unit(rng) < dip_chance) dipping = 3;
      const double off = dipping > 0 ? dip(rng) : base + 0.01 * unit(rng);
      if (dipping > 0) --dipping;
      pts.push_back({270.0 + off, 5.0 + 1.1 * k});
    }
    bool plain = true;
    for (size_t k = 1; k < pts.size() && plain; ++k) plain = waste.segment_in_waste(pts[k - 1], pts[k]);
    ASSERT_EQ(waste.polyline_in_waste(pts), plain) << "run " << run;
    in += plain ? 1 : 0;
    ++total;
  }
  EXPECT_GT(in, 30u);  // both answers occur
  EXPECT_LT(in, total - 30u);
}
