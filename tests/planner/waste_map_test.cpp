// WasteMap's fast paths give the answers of the plain tests they shortcut: the probes of a
// path (points_in_waste: middle first, skipped inside known waste discs) against one depth
// query per point, and path_in_waste against sampling the whole path and testing every chord;
// the depth grid's bounds hold the exact depth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "geometry/outline.hpp"
#include "planner/depth_grid.hpp"
#include "planner/tuning.hpp"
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

// Paths that leave the waste for a stretch g mm before they end, a few hundredths of a mm
// into material (within tol or past it): right arcs that come closest to the slot's side
// (x = 270, material at x < 270), and 80 mm straights that clip the plate's corner at
// (270, 0) (two chords of 40 mm). path_in_waste tests the chords of the last kTailFirstMm
// first, then the rest: the same answer as every chord, whether the chords that leave the
// waste lie in the last kTailFirstMm, before them, or (one chord) across where they meet.
TEST(WasteMap, PathTestWithItsTailFirstAnswersAsTestingEveryChord) {
  const planner::WasteMap waste(slotted_plate_with_hole(), 0.02);
  const double tol = waste.tolerance(), tail_mm = planner::tuning::kTailFirstMm, pi = std::numbers::pi;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> depth(0.0, 0.04), gap(0.0, 30.0), yc(60.0, 240.0), rho(40.0, 150.0),
      unit(0.0, 1.0);
  size_t in = 0, tail = 0, head = 0, seam = 0;
  for (int run = 0; run < 4000; ++run) {
    const double d = depth(rng), r = rho(rng);
    planner::DubinsPath path;
    if (run % 2) {
      // On a circle whose leftmost point is d deep: from 40 mm before it to g after it.
      const double g = gap(rng);
      const Point c{270.0 + r - d, yc(rng)};
      auto on_circle = [&](double phi) { return Pose{c + r * Point{std::cos(phi), std::sin(phi)}, phi - pi / 2}; };
      path = planner::shortest_dubins(on_circle(pi + 40.0 / r), on_circle(pi - g / r), r);
    } else {
      // Heading (1, 1) through (270 - d, d), the point of the corner's clip that is d deep.
      const double g = 80.0 * unit(rng);
      const Point m{270.0 - d, d}, u{std::sqrt(0.5), std::sqrt(0.5)};
      path = planner::shortest_dubins({m - (80.0 - g) * u, pi / 4}, {m + g * u, pi / 4}, r);
    }
    const bool plain = in_waste_by_every_chord(waste, path);
    ASSERT_EQ(waste.path_in_waste(path), plain) << "run " << run;
    in += plain ? 1 : 0;
    const planner::PathSamples ps(path, 50.0, 0.5 * tol);
    std::vector<size_t> out;
    for (size_t k = 1; k < ps.size(); ++k)
      if (!waste.segment_in_waste(ps.pose(k - 1).p, ps.pose(k).p)) out.push_back(k);
    if (out.empty()) continue;
    // Where the chords that leave the waste start: each within the tail, each before the
    // chord that leads into it, or that chord alone.
    auto in_tail = [&](size_t k) { return ps.arc(k - 1) > path.length - tail_mm; };
    auto is_seam = [&](size_t k) { return !in_tail(k) && ps.arc(k) > path.length - tail_mm; };
    if (std::all_of(out.begin(), out.end(), in_tail)) ++tail;
    else if (out.size() == 1 && is_seam(out[0])) ++seam;
    else if (std::none_of(out.begin(), out.end(), [&](size_t k) { return in_tail(k) || is_seam(k); })) ++head;
  }
  EXPECT_GT(in, 1000u);  // every kind occurs
  EXPECT_GT(tail, 100u);
  EXPECT_GT(head, 100u);
  EXPECT_GT(seam, 100u);
}
