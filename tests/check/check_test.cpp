// The checker on hand-built trajectories: a good circle cut passes every check; each fault
// built into it trips the check meant for it.
#include "check/check.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "trajectory_builder.hpp"

using namespace kerf;
using kerf::test::kPi;
using kerf::test::TrajectoryBuilder;
using check::Check;
using check::ViolationKind;

namespace {

constexpr double kRmin = 127.0;
constexpr double kFeed = 26.6;
constexpr double kDt = 0.05;
constexpr double kRadius = 200.0;

geometry::Outline disc() { return test::outline_of({test::circle({0, 0}, kRadius, 4000)}); }

// Lead-in from outside along x = 200 up to (200, 0), then the circle counter-clockwise
// (waste on the right) with 5 mm of overlap, then stop.
TrajectoryBuilder good_circle() {
  TrajectoryBuilder b(kRmin, kFeed, kDt);
  b.start({kRadius, -100.0}, kPi / 2).line(100.0, 'L', -1).arc(kRadius, 2 * kPi + 5.0 / kRadius, 'O', 0);
  return b;
}

check::CheckReport run(const formats::Trajectory& tr, const std::vector<geometry::Polyline>& unreachable = {},
                       check::CheckOptions opt = {}) {
  return check::check_trajectory(tr, disc(), unreachable, opt);
}

std::string describe(const check::CheckReport& r) {
  std::string s;
  for (const auto& v : r.violations)
    s += std::string(check::name(v.kind)) + " row " + std::to_string(v.row) + ": " + v.message + "\n";
  return s;
}

void expect_only(const check::CheckReport& r, std::initializer_list<Check> failing) {
  for (size_t c = 0; c < check::kCheckCount; ++c) {
    const Check k = static_cast<Check>(c);
    const bool should_fail = std::find(failing.begin(), failing.end(), k) != failing.end();
    EXPECT_EQ(!r.passed(k), should_fail) << check::name(k) << "\n" << describe(r);
  }
}

size_t count(const check::CheckReport& r, ViolationKind k) { return r.counts[static_cast<size_t>(k)]; }

}  // namespace

TEST(Check, GoodCirclePassesEveryCheck) {
  TrajectoryBuilder b = good_circle();
  b.stop();
  const auto r = run(b.get());
  EXPECT_TRUE(r.ok()) << describe(r);
  EXPECT_EQ(r.rows, b.get().rows.size());
  EXPECT_NEAR(r.length_forward, 100.0 + 2 * kPi * kRadius + 5.0, 0.1);
  EXPECT_EQ(r.length_reverse, 0.0);
  EXPECT_NEAR(r.coverage.fraction, 1.0, 1e-12);
  EXPECT_NEAR(r.coverage.target_length, 2 * kPi * kRadius, 0.01);
  EXPECT_EQ(r.coverage.longest_uncovered, 0.0);
  for (size_t c = 0; c < check::kCheckCount; ++c) {
    if (static_cast<Check>(c) != Check::Reverse) {
      EXPECT_GT(r.checked[c], 0u) << check::name(static_cast<Check>(c));
    }
  }
}

TEST(Check, ReversingAlongTheKerfWithItsHeadingPasses) {
  // Cut on, stop, retrace 30 mm of the arc backwards, stop, and cut on again over it.
  TrajectoryBuilder b = good_circle();
  b.stop().arc(kRadius, 30.0 / kRadius, 'I', 1, -1).stop().arc(kRadius, 40.0 / kRadius, 'O', 0).stop();
  const auto r = run(b.get());
  EXPECT_TRUE(r.ok()) << describe(r);
  EXPECT_NEAR(r.length_reverse, 30.0, 0.01);
  EXPECT_GT(r.checked[static_cast<size_t>(Check::Reverse)], 20u);
}

TEST(Check, TooTightATurnFailsCurvature) {
  // After the circle, a right turn of radius 60 into the waste outside.
  TrajectoryBuilder b = good_circle();
  b.arc(60.0, -kPi / 2, 'L', -1).stop();
  const auto r = run(b.get());
  expect_only(r, {Check::Curvature});
  EXPECT_GT(count(r, ViolationKind::Curvature), 0u);
  EXPECT_GT(count(r, ViolationKind::KappaColumn), 0u);
  const auto& v = r.violations.front();
  EXPECT_NEAR(v.amount, 1.0 / 60.0, 1e-6);
  EXPECT_NE(v.message.find("1/60.0 mm > 1/127 mm"), std::string::npos) << v.message;
}

TEST(Check, ReversingOffTheKerfFails) {
  // Straight back along the tangent from the end: the arc falls away from it (20^2 / 400 =
  // 1 mm), though the end comes near the lead-in, which is earlier kerf too.
  TrajectoryBuilder b = good_circle();
  b.stop().line(20.0, 'I', 1, -1).stop();
  const geometry::Point end = b.position();
  const double expected = std::min(geometry::norm(end) - kRadius, std::abs(end.x - kRadius));
  const auto r = run(b.get());
  expect_only(r, {Check::Reverse});
  EXPECT_GT(count(r, ViolationKind::ReverseOffKerf), 0u);
  double worst = 0;
  for (const auto& v : r.violations)
    if (v.kind == ViolationKind::ReverseOffKerf) worst = std::max(worst, v.amount);
  EXPECT_NEAR(worst, expected, 0.01);
  EXPECT_GT(worst, 0.3);
}

TEST(Check, ReversingWithTheWrongHeadingFails) {
  TrajectoryBuilder b = good_circle();
  b.stop().pivot(0.3).arc(kRadius, 30.0 / kRadius, 'I', 1, -1).stop();
  // The builder's reverse arc follows its own (turned) heading; put the positions back on
  // the kerf so that only the heading is wrong.
  auto& rows = b.get().rows;
  // From the pivot row on: pivot, the reverse rows, the final stop.
  const size_t first = rows.size() - 2 - static_cast<size_t>(std::ceil(30.0 / (kFeed * kDt)));
  const double end_angle = 2 * kPi + 5.0 / kRadius;
  for (size_t i = first; i + 1 < rows.size(); ++i) {
    const double s = (rows[i].t - rows[first].t) * kFeed;
    const double a = end_angle - s / kRadius;
    rows[i].x = kRadius * std::cos(a);
    rows[i].y = kRadius * std::sin(a);
    rows[i].theta = a + kPi / 2 + 0.3;
  }
  rows.back().x = rows[rows.size() - 2].x;
  rows.back().y = rows[rows.size() - 2].y;
  rows.back().theta = rows[rows.size() - 2].theta;
  const auto r = run(b.get());
  EXPECT_FALSE(r.passed(Check::Reverse)) << describe(r);
  EXPECT_GT(count(r, ViolationKind::ReverseHeading), 0u);
  EXPECT_EQ(count(r, ViolationKind::ReverseOffKerf), 0u);
  for (const auto& v : r.violations)
    if (v.kind == ViolationKind::ReverseHeading) {
      EXPECT_NEAR(v.amount, 0.3, 0.02);
    }
}

TEST(Check, PivotingInPlaceFails) {
  TrajectoryBuilder b = good_circle();
  b.stop().pivot(-0.5).line(10.0, 'L', -1).stop();  // turned outwards, into the waste
  const auto r = run(b.get());
  expect_only(r, {Check::Motion});
  EXPECT_EQ(count(r, ViolationKind::Pivot), 1u);
  EXPECT_EQ(count(r, ViolationKind::Heading), 0u);
}

TEST(Check, APathThroughThePartFails) {
  // A legal left turn (R 130 > Rmin) at the end, but inside the disc.
  TrajectoryBuilder b = good_circle();
  b.arc(130.0, 1.0, 'L', -1).stop();
  const auto r = run(b.get());
  expect_only(r, {Check::Part});
  double worst = 0;
  for (const auto& v : r.violations) worst = std::max(worst, v.amount);
  EXPECT_GT(worst, 5.0);
}

TEST(Check, KerfWidthCountsForEnteringThePart) {
  // The same good path with a 1 mm kerf: the path lies on the drawing, so the kerf's edge
  // is 0.5 mm into the part, and the offset target curve is 0.5 mm away from the path.
  TrajectoryBuilder b = good_circle();
  b.stop();
  b.get().meta.kerf = 1.0;
  const auto r = run(b.get());
  EXPECT_FALSE(r.passed(Check::Part));
  EXPECT_FALSE(r.passed(Check::Coverage));
  // Cutting on the offset curve (radius 200.5) passes.
  TrajectoryBuilder o(kRmin, kFeed, kDt);
  o.start({kRadius + 0.5, -100.0}, kPi / 2).line(100.0, 'L', -1).arc(kRadius + 0.5, 2 * kPi + 0.03, 'O', 0).stop();
  o.get().meta.kerf = 1.0;
  const auto r2 = run(o.get());
  EXPECT_TRUE(r2.ok()) << describe(r2);
  EXPECT_NEAR(r2.coverage.target_length, 2 * kPi * (kRadius + 0.5), 0.05);
}

TEST(Check, ASkippedStretchFailsCoverageUntilReportedUnreachable) {
  TrajectoryBuilder b(kRmin, kFeed, kDt);
  const double skipped = 0.3;  // rad, 60 mm of the curve
  b.start({kRadius, -100.0}, kPi / 2).line(100.0, 'L', -1).arc(kRadius, 2 * kPi - skipped, 'O', 0).stop();
  const auto r = run(b.get());
  expect_only(r, {Check::Coverage});
  EXPECT_EQ(r.coverage.uncovered_stretches, 1u);
  // Uncovered: 60 mm less 0.25 mm past the end of the cut and the stretch that the
  // tangent lead-in passes within 0.25 mm of (R acos(1 - 0.25 / R), 10 mm).
  const double uncovered = skipped * kRadius - 0.25 - kRadius * std::acos(1 - 0.25 / kRadius);
  EXPECT_NEAR(r.coverage.longest_uncovered, uncovered, 0.6);
  EXPECT_NEAR(r.coverage.fraction, 1.0 - uncovered / (2 * kPi * kRadius), 1e-3);

  std::vector<geometry::Polyline> unreachable(1);
  const int n = 60;  // 1 mm spacing, as plan.json writes it
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * kPi - skipped + skipped * i / n;
    unreachable[0].push_back({kRadius * std::cos(a), kRadius * std::sin(a)});
  }
  const auto r2 = run(b.get(), unreachable);
  EXPECT_TRUE(r2.ok()) << describe(r2);
  EXPECT_NEAR(r2.coverage.excluded_length, skipped * kRadius, 1.5);
  EXPECT_NEAR(r2.coverage.fraction, 1.0, 1e-12);
  EXPECT_LT(r2.coverage.fraction_of_all, 1.0);

  // Reporting only half of the stretch leaves the other half uncovered.
  unreachable[0].resize(n / 2);
  EXPECT_FALSE(run(b.get(), unreachable).passed(Check::Coverage));
}

TEST(Check, TooFastFailsLimits) {
  TrajectoryBuilder b(kRmin, kFeed, kDt);
  b.start({kRadius, -100.0}, kPi / 2).line(100.0, 'L', -1).arc(kRadius, 2 * kPi + 0.03, 'O', 0, 1, 1.2).stop();
  const auto r = run(b.get());
  expect_only(r, {Check::Limits});
  EXPECT_GT(count(r, ViolationKind::Speed), 0u);
  EXPECT_NEAR(r.violations.front().amount, 1.2 * kFeed, 1e-6);
  // The same with the row's v written as feed: the distance per time still gives it away.
  for (auto& row : b.get().rows) row.v = std::min(row.v, kFeed);
  const auto r2 = run(b.get());
  EXPECT_FALSE(r2.passed(Check::Limits));
  EXPECT_NEAR(r2.violations.front().amount, 1.2 * kFeed, 0.01);
}

TEST(Check, AJumpInThetaFailsMotion) {
  TrajectoryBuilder b = good_circle();
  b.stop();
  auto& rows = b.get().rows;
  for (size_t i = rows.size() / 2; i < rows.size(); ++i) rows[i].theta -= 2 * kPi;
  const auto r = run(b.get());
  expect_only(r, {Check::Motion});
  EXPECT_EQ(count(r, ViolationKind::ThetaJump), 1u);
}

TEST(Check, AccelerationAndWheelSpeedLimitsFromMetadata) {
  TrajectoryBuilder b = good_circle();
  b.stop();
  EXPECT_TRUE(run(b.get()).ok());
  b.get().meta.accel = 100.0;  // the start row jumps from 0 to feed in one step of 0.05 s
  b.get().meta.wheel_base = 235.0;
  b.get().meta.wheel_max = kFeed * (1 + 235.0 / 2 / kRadius) * 0.99;
  const auto r = run(b.get());
  expect_only(r, {Check::Limits});
  EXPECT_GT(count(r, ViolationKind::Accel), 0u);
  EXPECT_GT(count(r, ViolationKind::WheelSpeed), 0u);
  // Options override the metadata.
  check::CheckOptions opt;
  opt.accel = 1e4;
  opt.wheel_max = 1e3;
  EXPECT_TRUE(run(b.get(), {}, opt).ok());
}

// Rows are written with t to 1e-6 s: an event row and a grid row can print the same t while
// the speed has changed by what the acceleration allows in that much time.
TEST(Check, AccelerationAllowsRowsThatPrintTheSameTime) {
  TrajectoryBuilder b = good_circle();
  b.stop();
  auto& rows = b.get().rows;
  const double limit = 50.0;
  b.get().meta.accel = limit;
  rows.erase(rows.begin() + 1, rows.end() - 1);  // two rows far apart in time: no other limit
  rows.back().t = rows.front().t + 1e3;
  rows.back().v = rows.front().v;
  formats::TrajectoryRow twin = rows.front();
  twin.v = rows.front().v + 0.5 * limit * 2e-6;  // within what 2e-6 s of that acceleration allows
  rows.insert(rows.begin() + 1, twin);
  EXPECT_EQ(count(run(b.get()), ViolationKind::Accel), 0u);
  rows[1].v = rows.front().v + 1e-2;  // far more than any acceleration in no time
  EXPECT_EQ(count(run(b.get()), ViolationKind::Accel), 1u);
}

TEST(Check, DirAndLabelColumns) {
  TrajectoryBuilder b = good_circle();
  b.stop();
  auto& rows = b.get().rows;
  rows[10].dir = -1;
  rows[20].kind = 'X';
  rows[30].section = 4;  // a link row with a section
  const auto r = run(b.get());
  expect_only(r, {Check::Limits});
  EXPECT_EQ(count(r, ViolationKind::DirSign), 1u);
  EXPECT_EQ(count(r, ViolationKind::Label), 2u);
}

TEST(Check, TimeGoingBackFails) {
  TrajectoryBuilder b = good_circle();
  b.stop();
  b.get().rows[50].t -= 1.0;
  const auto r = run(b.get());
  EXPECT_GT(count(r, ViolationKind::TimeOrder), 0u);
}

TEST(Check, RminOptionOverridesMetadata) {
  TrajectoryBuilder b = good_circle();
  b.stop();
  check::CheckOptions opt;
  opt.rmin = 250.0;  // the circle's 200 mm is now too tight
  const auto r = run(b.get(), {}, opt);
  EXPECT_FALSE(r.passed(Check::Curvature));
  EXPECT_EQ(r.rmin, 250.0);
}

TEST(Check, ViolationsMergeIntoRuns) {
  TrajectoryBuilder b = good_circle();
  b.arc(60.0, -kPi / 2, 'L', -1).stop();
  const auto r = run(b.get());
  size_t curvature_runs = 0;
  for (const auto& v : r.violations) curvature_runs += v.kind == ViolationKind::Curvature;
  EXPECT_EQ(curvature_runs, 1u);
  EXPECT_GT(count(r, ViolationKind::Curvature), 50u);
}

TEST(Check, LiftedMovesBetweenCutsAreExempt) {
  // Two cut runs: the blade leaves the material between them, so the jump is no fault.
  TrajectoryBuilder b = good_circle();
  b.stop();
  auto tr = b.get();
  auto tail = tr.rows.back();
  tail.cut = 1;
  tail.t += 10.0;
  tail.x = 0.0;
  tail.y = 0.0;  // the centre of the disc: a pilot hole would be there, but it is material
  tr.rows.push_back(tail);
  const auto r = run(tr);
  EXPECT_TRUE(r.passed(Check::Motion)) << describe(r);
  EXPECT_FALSE(r.passed(Check::Part));  // the row itself is inside the part
  EXPECT_GT(r.length_lifted, 199.0);
}

TEST(Check, BadParametersThrow) {
  TrajectoryBuilder b = good_circle();
  check::CheckOptions opt;
  opt.rmin = 0.0;
  EXPECT_THROW(run(b.get(), {}, opt), std::invalid_argument);
}

TEST(Check, HundredThousandRowsAndVerticesInSeconds) {
  // 10^5 rows around a 10^5-vertex outline of radius 2500 mm (15.7 m of cut), with a
  // reverse stretch, so that every index is exercised at scale.
  const double R = 2500.0;
  const auto outline = test::outline_of({test::circle({0, 0}, R, 100000)});
  TrajectoryBuilder b(kRmin, 160.0, 0.001);  // 0.16 mm steps
  b.start({R, -10.0}, kPi / 2).line(10.0, 'L', -1).arc(R, 2 * kPi * 0.99, 'O', 0).stop().arc(R, 0.01, 'I', 1, -1)
      .stop().arc(R, 0.01 + 2 * kPi * 0.01 + 0.001, 'O', 0).stop();
  const auto& tr = b.get();
  EXPECT_GT(tr.rows.size(), 90000u);
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = check::check_trajectory(tr, outline, {}, {});
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(r.ok()) << describe(r);
  std::printf("check of %zu rows against %zu vertices: %.2f s\n", tr.rows.size(), outline.loops[0].points.size(), secs);
}

TEST(Check, HundredThousandRowsInsideThePartStayFast) {
  // Everything in violation: a circle 10 mm inside a 10^5-vertex disc, and one deep inside.
  const double R = 2500.0;
  const auto outline = test::outline_of({test::circle({0, 0}, R, 100000)});
  for (double r : {R - 10.0, 1000.0}) {
    TrajectoryBuilder b(kRmin, 160.0, 0.001);
    b.start({r, 0.0}, kPi / 2).arc(r, 2 * kPi * std::min(1.0, 15000.0 / (2 * kPi * r)), 'O', 0).stop();
    const auto t0 = std::chrono::steady_clock::now();
    const auto rep = check::check_trajectory(b.get(), outline, {}, {});
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_FALSE(rep.passed(Check::Part));
    EXPECT_EQ(count(rep, ViolationKind::EntersPart), b.get().rows.size() - 1);
    double worst = 0;
    for (const auto& v : rep.violations)
      if (v.kind == ViolationKind::EntersPart) worst = std::max(worst, v.amount);
    EXPECT_NEAR(worst, std::min(R - r, 20.0), 0.01);
    std::printf("%zu rows %.0f mm inside the part: %.2f s\n", b.get().rows.size(), R - r, secs);
  }
}
