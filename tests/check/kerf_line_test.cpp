// The checker's own kerf offset (src/check/kerf_line.hpp): the kerf line of simple drawings
// against their analytic lengths and distances, and kerf check refusing a trajectory planned
// with a wrong offset (too far, or into the part) that a checker sharing the planner's offset
// code could not see.
#include "check/kerf_line.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "check/check.hpp"
#include "trajectory_builder.hpp"

using namespace kerf;
using kerf::test::kPi;
using kerf::test::TrajectoryBuilder;

namespace {

constexpr double kStep = 0.5;  // the coverage check's sampling step (check::Tolerances)

geometry::Polyline square(double x0, double y0, double side, bool clockwise) {
  geometry::Polyline p{{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
  if (clockwise) std::reverse(p.begin(), p.end());
  return p;
}

double distance_to_drawing(const geometry::Outline& o, geometry::Point p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& loop : o.loops)
    for (size_t i = 0; i < loop.points.size(); ++i) {
      const geometry::Point a = loop.points[i], b = loop.points[(i + 1) % loop.points.size()], d = b - a;
      const double u = std::clamp(geometry::dot(p - a, d) / geometry::dot(d, d), 0.0, 1.0);
      best = std::min(best, geometry::distance(p, a + u * d));
    }
  return best;
}

double length_of(const std::vector<check::detail::KerfLineSample>& line) {
  double s = 0.0;
  for (const auto& q : line) s += q.weight;
  return s;
}

// A 200 mm square plate with a 60 mm square hole: L grows the plate by e (round corners) and
// shrinks the hole by e (sharp corners).
geometry::Outline plate() {
  return test::outline_of({square(0, 0, 200, false), square(70, 70, 60, true)});
}

}  // namespace

TEST(KerfLine, EverySampleLiesHalfTheKerfIntoTheWaste) {
  const geometry::Outline o = plate();
  const check::detail::Material material(o);
  const double e = 2.0;
  const auto L = check::detail::kerf_line(o, material, e, kStep);
  ASSERT_EQ(L.size(), 2u);
  for (const auto& line : L)
    for (const auto& q : line) {
      EXPECT_NEAR(distance_to_drawing(o, q.p), e, 1e-9);
      EXPECT_FALSE(material.inside_by_ray(q.p)) << q.p.x << ", " << q.p.y;
    }
  // Outer: the square's sides plus a quarter circle of radius e at each corner; hole: a square
  // of side 60 - 2e. Sample weights add up to those lengths within a step at each corner.
  EXPECT_NEAR(length_of(L[0]), 4 * 200 + 2 * kPi * e, 4 * kStep);
  EXPECT_NEAR(length_of(L[1]), 4 * (60 - 2 * e), 4 * kStep);
}

TEST(KerfLine, AFinelyDrawnHoleKeepsItsWholeLength) {
  // 4000 vertices on a 30 mm hole: edges far shorter than the sampling step, each turning
  // right a little; their moved copies are trimmed where they meet, not dropped.
  geometry::Polyline hole = test::circle({100, 100}, 30.0, 4000);
  std::reverse(hole.begin(), hole.end());
  const geometry::Outline o = test::outline_of({square(0, 0, 200, false), hole});
  const check::detail::Material material(o);
  const double e = 1.0;
  const auto L = check::detail::kerf_line(o, material, e, kStep);
  EXPECT_NEAR(length_of(L[1]), 2 * kPi * (30.0 - e), 0.01 * 2 * kPi * 30.0);
  for (const auto& q : L[1]) EXPECT_NEAR(distance_to_drawing(o, q.p), e, 1e-6);
}

TEST(KerfLine, OffsetZeroIsTheDrawingAndNarrowFeaturesVanish) {
  const geometry::Outline o = plate();
  const check::detail::Material material(o);
  const auto L0 = check::detail::kerf_line(o, material, 0.0, kStep);
  EXPECT_NEAR(length_of(L0[0]), 800.0, 1e-9);
  EXPECT_NEAR(length_of(L0[1]), 240.0, 1e-9);
  // A 3 mm hole has no room for a 4 mm kerf: no sample of its L is left.
  const geometry::Outline slot = test::outline_of({square(0, 0, 200, false), square(50, 50, 3, true)});
  const auto L = check::detail::kerf_line(slot, check::detail::Material(slot), 2.0, kStep);
  EXPECT_TRUE(L[1].empty());
  EXPECT_FALSE(L[0].empty());
}

// A disc of radius 200 cut with a 1 mm kerf: the blade's centre belongs at radius 200.5.
class WrongOffset : public ::testing::Test {
 protected:
  static constexpr double kR = 200.0, kKerf = 1.0, kRmin = 127.0;
  geometry::Outline disc_ = test::outline_of({test::circle({0, 0}, kR, 4000)});

  check::CheckReport cut_at(double radius) const {
    TrajectoryBuilder b(kRmin, 26.6, 0.05);
    b.start({radius, -100.0}, kPi / 2).line(100.0, 'L', -1).arc(radius, 2 * kPi + 0.03, 'O', 0).stop();
    b.get().meta.kerf = kKerf;
    return check::check_trajectory(b.get(), disc_, {}, {});
  }
};

TEST_F(WrongOffset, TheRightOffsetPasses) {
  const check::CheckReport r = cut_at(kR + 0.5 * kKerf);
  EXPECT_TRUE(r.ok());
  EXPECT_NEAR(r.coverage.target_length, 2 * kPi * (kR + 0.5 * kKerf), 0.05);
}

TEST_F(WrongOffset, TheWholeKerfInsteadOfHalfIsRefused) {
  // Offset by the full kerf: clear of the part, so only the checker's own kerf line sees it.
  const check::CheckReport r = cut_at(kR + kKerf);
  EXPECT_TRUE(r.passed(check::Check::Part));
  EXPECT_FALSE(r.passed(check::Check::Coverage));
  EXPECT_LT(r.coverage.fraction, 0.01);
}

TEST_F(WrongOffset, AnOffsetIntoThePartIsRefused) {
  const check::CheckReport r = cut_at(kR - 0.5 * kKerf);
  EXPECT_FALSE(r.passed(check::Check::Part));
  EXPECT_FALSE(r.passed(check::Check::Coverage));
}
