// The link search with its leg memo gives the links of the search without it: the same
// kind, length and legs (word and segment lengths, bit for bit), whether a pair of poses is
// asked for once or again, from the same pose towards many, and at either level. And the
// search gives the links of the algorithm written plainly (no memo, every bound taken).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>

#include "geometry/outline.hpp"
#include "planner/connect.hpp"
#include "planner/leg_memo.hpp"
#include "planner/tuning.hpp"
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

// The shortest word from a to b below `limit` that stays in waste, each built from a.
std::optional<planner::DubinsPath> plain_leg(const Pose& a, const Pose& b, const planner::WasteMap& waste, double rmin,
                                             double limit) {
  for (const planner::DubinsSolution& s : planner::dubins_solutions_by_length(a, b, rmin)) {
    if (s.length >= limit) return std::nullopt;
    planner::DubinsPath p = planner::dubins_build(a, rmin, s);
    if (waste.path_in_waste(p)) return p;
  }
  return std::nullopt;
}

// connect() at ConnectLevel::Full, written plainly: one Dubins path, else the first strictly
// shortest pair of legs through the four mirror poses, else through the nearest via points'
// headings; each pair's lower bound taken whatever the limit.
planner::Connection plain_connect(const Pose& from, const Pose& to, const planner::ConnectContext& ctx) {
  const planner::WasteMap& waste = *ctx.waste;
  planner::Connection c;
  if (geometry::distance(from.p, to.p) <= 1e-9 * std::max(1.0, ctx.rmin) &&
      std::abs(geometry::wrap_angle(from.theta - to.theta)) <= 1e-9) {
    c.ok = true;
    return c;
  }
  if (auto p = plain_leg(from, to, waste, ctx.rmin, INFINITY)) {
    c.ok = true;
    c.kind = planner::LinkKind::Dubins;
    c.legs = {*p};
    c.length = p->length;
    return c;
  }
  double limit = INFINITY;
  auto through = [&](const Pose& via, planner::LinkKind kind) {
    if (planner::shortest_dubins_length(from, via, ctx.rmin) + planner::shortest_dubins_length(via, to, ctx.rmin) >= limit)
      return;
    const auto first = plain_leg(from, via, waste, ctx.rmin, limit);
    if (!first) return;
    const auto second = plain_leg(via, to, waste, ctx.rmin, limit - first->length);
    if (!second || !(first->length + second->length < limit)) return;
    c = {true, kind, {*first, *second}, first->length + second->length};
    limit = c.length;
  };
  const double pi = std::numbers::pi;
  for (const Pose& base : {from, to})
    for (double side : {-1.0, 1.0})
      through({base.p + (planner::tuning::kMirrorRmin * ctx.rmin) * geometry::Point{side * std::sin(base.theta),
                                                                                    -side * std::cos(base.theta)},
               base.theta + pi},
              planner::LinkKind::DoubleDubins);
  if (c.ok) return c;
  std::vector<geometry::Point> vias = ctx.via_points;
  std::sort(vias.begin(), vias.end(), [&](geometry::Point a, geometry::Point b) {
    return geometry::distance(from.p, a) + geometry::distance(a, to.p) <
           geometry::distance(from.p, b) + geometry::distance(b, to.p);
  });
  for (size_t i = 0; i < vias.size() && i < planner::tuning::kMaxVias; ++i)
    for (int k = 0; k < planner::tuning::kViaHeadings; ++k)
      through({vias[i], 2.0 * pi * k / planner::tuning::kViaHeadings}, planner::LinkKind::Search);
  return c;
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
  size_t ok = 0, failed = 0, doubles = 0, vias = 0, other = 0;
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
          if (level == planner::ConnectLevel::Full) {
            // The search (its lower bounds left out below no limit, each word built from
            // one sincos) gives the plain algorithm's link.
            expect_same(fresh, plain_connect(from, to, plain));
            (fresh.kind == planner::LinkKind::DoubleDubins ? doubles : fresh.kind == planner::LinkKind::Search ? vias : other) +=
                fresh.ok ? 1 : 0;
          }
        }
  }
  EXPECT_GT(ok, 40u);  // both outcomes occur
  EXPECT_GT(failed, 40u);
  std::printf("full links: %zu double Dubins, %zu through a via, %zu other\n", doubles, vias, other);
  EXPECT_GT(doubles, 0u);  // both stages find links
  EXPECT_GT(vias, 0u);
}
