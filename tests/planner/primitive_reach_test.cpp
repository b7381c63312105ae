// PrimitiveReach turns a word away only when the path test would: every word it says leaves
// the waste fails WasteMap::path_in_waste and holds a point deeper than the 1.5 tol that no
// path passing it reaches; and it finds the point where a primitive plainly enters material.
#include "planner/primitive_reach.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "geometry/outline.hpp"
#include "planner/tuning.hpp"
#include "planner/waste_map.hpp"
#include "tests/planner/slotted_plate.hpp"

using namespace kerf;
using geometry::Point;
using geometry::Pose;
using planner::PrimitiveReach;
using planner::SegmentKind;

namespace {

constexpr double kPi = std::numbers::pi;

// Whether the segment holds a point deeper than `level` (mm), from samples 0.01 mm apart.
bool goes_deeper(const planner::WasteMap& waste, const planner::DubinsSegment& seg, double level) {
  for (double u = 0.0; u <= seg.length; u += 0.01)
    if (waste.depth(planner::pose_at(seg, u).p) > level) return true;
  return false;
}

// A pose on the plate's boundary, heading along it give or take `spread`, where links start
// and end: round the slot's end and mouth, the hole, and the outer edge.
Pose pose_near_the_boundary(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), turn(-spread, spread);
  const double t = unit(rng);
  switch (static_cast<int>(unit(rng) * 4)) {
    case 0: return {{270.0, 300.0 * t}, kPi / 2 + turn(rng)};           // the slot's left wall
    case 1: return {{270.0 + 60.0 * t, 300.0}, turn(rng)};              // the slot's end
    case 2: return {{400.0 + 100.0 * t, 400.0}, turn(rng)};             // the hole's bottom
    default: return {{600.0 * t, 0.0}, kPi + turn(rng)};                // the outer edge
  }
}

}  // namespace

TEST(PrimitiveReach, TurnsAwayOnlyWordsThatLeaveTheWaste) {
  const planner::WasteMap waste(kerf::test::slotted_plate_with_hole(), 0.02);
  const double tol = waste.tolerance();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> rho(5.0, 60.0);
  size_t by_start = 0, by_goal = 0, passing = 0, words = 0;
  for (int run = 0; run < 600; ++run) {
    const Pose a = pose_near_the_boundary(rng, 0.6), b = pose_near_the_boundary(rng, 0.6);
    const double r = rho(rng);
    PrimitiveReach leaving(waste, a, r, PrimitiveReach::End::Start), arriving(waste, b, r, PrimitiveReach::End::Goal);
    for (const planner::DubinsSolution& s : planner::dubins_solutions_by_length(a, b, r)) {
      ++words;
      const planner::DubinsPath path = planner::dubins_build(a, r, s);
      const bool in_waste = waste.path_in_waste(path);
      passing += in_waste ? 1 : 0;
      const bool start = leaving.leaves(s), goal = arriving.leaves(s);
      by_start += start ? 1 : 0;
      by_goal += goal ? 1 : 0;
      if (!start && !goal) continue;
      ASSERT_FALSE(in_waste) << "run " << run << " " << planner::to_string(s.word);
      const planner::DubinsSegment& seg = path.segments[start ? 0 : 2];
      ASSERT_TRUE(goes_deeper(waste, seg, 1.5 * tol)) << "run " << run << " " << planner::to_string(s.word);
    }
  }
  // Both ends turn words away, and enough words pass for a wrong turn to show.
  EXPECT_GT(by_start, words / 10);
  EXPECT_GT(by_goal, words / 10);
  EXPECT_GT(passing, words / 40);
}

TEST(PrimitiveReach, FindsWhereAPrimitiveEntersTheMaterial) {
  // A 100 mm square of material; the poses 5 mm to its left, at mid-height (the primitives
  // are sampled no farther than kReachSpanMm).
  const geometry::Polyline square{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const planner::WasteMap waste(geometry::build_outline({{square, "square"}}, {}), 0.02);
  const double step = planner::tuning::kReachStepMm;
  ASSERT_GT(planner::tuning::kReachSpanMm, 5.04 + step);
  PrimitiveReach towards(waste, {{-5.0, 50.0}, 0.0}, 2.0, PrimitiveReach::End::Start);
  EXPECT_FALSE(towards.leaves(SegmentKind::Straight, 5.0));  // up to the edge
  EXPECT_TRUE(towards.leaves(SegmentKind::Straight, 5.05 + step));
  // Radius 2 from 5 mm out: both circles stay 3 mm clear of the edge.
  EXPECT_FALSE(towards.leaves(SegmentKind::Left, 2 * kPi * 2.0));
  EXPECT_FALSE(towards.leaves(SegmentKind::Right, 2 * kPi * 2.0));
  PrimitiveReach away(waste, {{-5.0, 50.0}, kPi}, 2.0, PrimitiveReach::End::Start);
  EXPECT_FALSE(away.leaves(SegmentKind::Straight, 1000.0));
  // Arriving heading -x: the last straight came from inside the square once longer than 5 mm.
  PrimitiveReach arriving(waste, {{-5.0, 50.0}, kPi}, 2.0, PrimitiveReach::End::Goal);
  EXPECT_FALSE(arriving.leaves(SegmentKind::Straight, 5.0));
  EXPECT_TRUE(arriving.leaves(SegmentKind::Straight, 5.05 + step));
  // Arriving heading +y along the edge, 1 mm out: a right arc into it swept round through the
  // material (its centre 4 mm inside), a left arc through the waste (its centre 6 mm out).
  PrimitiveReach along(waste, {{-1.0, 50.0}, kPi / 2}, 5.0, PrimitiveReach::End::Goal);
  EXPECT_TRUE(along.leaves(SegmentKind::Right, kPi * 5.0));
  EXPECT_FALSE(along.leaves(SegmentKind::Left, 2 * kPi * 5.0 - 0.1));
}
