// The link search with its leg memo gives the links of the search without it: the same
// kind, length and legs (word and segment lengths, bit for bit), whether a pair of poses is
// asked for once or again, from the same pose towards many, and at either level.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "geometry/outline.hpp"
#include "planner/connect.hpp"
#include "planner/leg_memo.hpp"
#include "planner/waste_map.hpp"
#include "tests/planner/slotted_plate.hpp"

using namespace kerf;
using kerf::test::slotted_plate_with_hole;
using geometry::Pose;

namespace {

void expect_same(const planner::Connection& a, const planner::Connection& b) {
  ASSERT_EQ(a.ok, b.ok);
  ASSERT_EQ(a.kind, b.kind);
  ASSERT_EQ(a.length, b.length);
  ASSERT_EQ(a.legs.size(), b.legs.size());
  for (size_t i = 0; i < a.legs.size(); ++i) {
    ASSERT_EQ(a.legs[i].word, b.legs[i].word);
    ASSERT_EQ(a.legs[i].lengths, b.legs[i].lengths);
    ASSERT_EQ(a.legs[i].end.p, b.legs[i].end.p);
  }
}

}  // namespace

TEST(Connect, LegMemoAnswersAsSearchingAfresh) {
  const planner::WasteMap waste(slotted_plate_with_hole(), 0.02);
  planner::ConnectContext plain;
  plain.waste = &waste;
  plain.rmin = 40.0;
  // Via points in the open waste round the plate and in the slot.
  for (double x = -150; x <= 750; x += 150) plain.via_points.push_back({x, -100});
  for (double x = -150; x <= 750; x += 150) plain.via_points.push_back({x, 700});
  plain.via_points.push_back({300, 150});
  planner::LegMemo memo;
  planner::ConnectContext with = plain;
  with.legs = &memo;

  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> xy(-200.0, 800.0), heading(-std::numbers::pi, std::numbers::pi);
  auto pose_in_waste = [&] {
    for (;;) {
      const Pose p{{xy(rng), xy(rng)}, heading(rng)};
      if (waste.depth(p.p) < -1.0) return p;
    }
  };
  size_t ok = 0, failed = 0;
  for (int round = 0; round < 40; ++round) {
    // One blade pose towards several goals, each goal asked for twice (a failed link tried
    // again), at both levels: the legs from the blade and through the vias repeat.
    const Pose from = pose_in_waste();
    std::vector<Pose> goals;
    for (int g = 0; g < 4; ++g) goals.push_back(pose_in_waste());
    for (int pass = 0; pass < 2; ++pass)
      for (const Pose& to : goals)
        for (const planner::ConnectLevel level : {planner::ConnectLevel::Single, planner::ConnectLevel::Full}) {
          const planner::Connection fresh = planner::connect(from, to, plain, level);
          expect_same(planner::connect(from, to, with, level), fresh);
          (fresh.ok ? ok : failed) += 1;
        }
  }
  EXPECT_GT(ok, 40u);  // both outcomes occur
  EXPECT_GT(failed, 40u);
}
