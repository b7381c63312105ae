// kerf diff's figures on synthetic runs with known answers (docs/diff.md): a circle tracked
// 2 mm outside, a robot 1 s late on the right path, a noisy path of known sigma, paths that
// cross or retrace themselves, per-section figures, coverage and the run log's statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "diff/figures.hpp"
#include "diff/log.hpp"
#include "diff/match.hpp"
#include "tests/diff/synthetic.hpp"

namespace {

namespace td = kerf::test::diff;
using kerf::diff::DiffResult;
using kerf::diff::Log;
using kerf::diff::PlanPath;
using kerf::formats::Trajectory;

// The target: figures agree with the known answers within 0.05 mm (and 0.05 s for
// lag). Synthetic plans interpolate their curves to well under 0.01 mm, so this is the bound.
constexpr double kKnownMm = 0.05;
constexpr double kKnownS = 0.05;
constexpr double kKnownRad = 1e-3;  // headings copied from the plan, to interpolation error
constexpr double kFeed = 26.6;      // mm/s
constexpr double kPlanDt = 0.05;    // s, as kerf plan writes
constexpr double kLogDt = 0.05;     // s, kerf-run's 20 Hz

Log log_of(const std::vector<td::SynthRow>& rows, kerf::diff::LogKind kind = kerf::diff::LogKind::Truth) {
  Log log;
  log.path = "synthetic.csv";
  log.kind = kind;
  for (const td::SynthRow& s : rows) {
    kerf::diff::LogRow r;
    r.t = s.t;
    r.x = s.pose.x;
    r.y = s.pose.y;
    r.theta = s.pose.theta;
    r.solve_ms = s.solve_ms;
    r.status = kerf::diff::parse_status(s.status).value();
    log.rows.push_back(r);
  }
  return log;
}

// The robot exactly on the plan's clock shifted by `clock` s, offset `left` mm to the left.
std::vector<td::SynthRow> follow(const Trajectory& plan, double clock = 0.0, double left = 0.0) {
  std::vector<td::SynthRow> rows;
  const double end = plan.rows.back().t;
  for (double t = 0.0; t <= end + 1e-9; t += kLogDt) {
    td::Pose p = td::plan_pose(plan, t);
    p.x += -std::sin(p.theta) * left;
    p.y += std::cos(p.theta) * left;
    rows.push_back({t + clock, p});
  }
  return rows;
}

DiffResult run_diff(const Trajectory& plan, const Log& log, kerf::diff::DiffOptions options = {}) {
  const PlanPath path(plan, "plan.traj.csv");
  return kerf::diff::diff(path, log, options);
}

TEST(DiffKnownAnswers, CircleTrackedTwoMillimetresOutside) {
  const Trajectory plan = td::plan_along(td::circle(120.0), 0.0, 2.0 * M_PI, kFeed, kPlanDt);
  // 2 mm outside a counter-clockwise circle is 2 mm right of the heading; the log's clock
  // starts elsewhere (kerf-sim's), which must not matter.
  const DiffResult r = run_diff(plan, log_of(follow(plan, 37.0, -2.0)));
  EXPECT_NEAR(r.overall.cross_track.max, 2.0, kKnownMm);
  EXPECT_NEAR(r.overall.cross_track.rms, 2.0, kKnownMm);
  EXPECT_NEAR(r.overall.cross_track.p95, 2.0, kKnownMm);
  EXPECT_NEAR(r.overall.cross_track.mean, -2.0, kKnownMm);
  EXPECT_LT(r.overall.along_track.max, kKnownS);
  EXPECT_LT(r.overall.heading.max, kKnownRad);
  ASSERT_TRUE(r.radial.has_value());
  EXPECT_NEAR(r.radial->circle.cx, 0.0, kKnownMm);
  EXPECT_NEAR(r.radial->circle.cy, 0.0, kKnownMm);
  EXPECT_NEAR(r.radial->circle.radius, 120.0, kKnownMm);
  EXPECT_NEAR(r.radial->error.max, 2.0, kKnownMm);
  EXPECT_NEAR(r.radial->error.mean, 2.0, kKnownMm);
  EXPECT_NEAR(r.radial->error.p95, 2.0, kKnownMm);
  // 2 mm off is not within the 1 mm coverage tolerance anywhere; within 3 mm it is all covered.
  EXPECT_NEAR(r.coverage.fraction, 0.0, 1e-9);
  kerf::diff::DiffOptions wide;
  wide.coverage_tolerance_mm = 3.0;
  const DiffResult w = run_diff(plan, log_of(follow(plan, 37.0, -2.0)), wide);
  EXPECT_NEAR(w.coverage.covered_mm, w.coverage.planned_mm, kKnownMm);
  EXPECT_TRUE(r.time.arrived);
  EXPECT_NEAR(r.time.run_s, r.time.plan_s, kKnownS);
}

TEST(DiffKnownAnswers, RobotOneSecondLateOnTheRightPath) {
  const Trajectory plan = td::plan_along(td::circle(200.0), 0.0, 1.5 * M_PI, kFeed, kPlanDt);
  const double end = plan.rows.back().t, stall_at = 0.5 * end;
  std::vector<td::SynthRow> rows;
  // On time to halfway, stalled there for 1 s, then on the path 1 s behind the plan.
  for (double t = 0.0; t <= end + 1.0 + 1e-9; t += kLogDt) {
    const double plan_t = t < stall_at ? t : t < stall_at + 1.0 ? stall_at : t - 1.0;
    rows.push_back({t + 500.0, td::plan_pose(plan, plan_t)});
  }
  const DiffResult r = run_diff(plan, log_of(rows));
  EXPECT_LT(r.overall.cross_track.max, kKnownMm);
  EXPECT_NEAR(r.overall.along_track.max, 1.0, kKnownS);
  EXPECT_NEAR(r.matches.back().lag, 1.0, kKnownS);
  EXPECT_NEAR(r.overall.along_track.p95, 1.0, kKnownS);
  // Half the run on time, half 1 s late (the stall's ramp aside): RMS sqrt(1/2).
  EXPECT_NEAR(r.overall.along_track.rms, std::sqrt(0.5), 0.02);
  EXPECT_NEAR(r.time.run_s, r.time.plan_s + 1.0, kKnownS);
  EXPECT_NEAR(r.coverage.fraction, 1.0, 1e-3);
}

// Noise of known sigma on both axes: the cross-track error is the noise's normal component,
// N(0, sigma^2), and the heading error N(0, sigma_theta^2).
TEST(DiffKnownAnswers, NoisyPathOfKnownSigma) {
  constexpr double kSigma = 1.0;           // mm per axis
  constexpr double kSigmaTheta = 0.01;     // rad
  constexpr int kRows = 100000;
  // Tolerances from the sampling distributions at N = 1e5, five standard deviations each:
  // RMS: sd = sigma / sqrt(2N) = 0.0022 sigma; p95 of |N(0,1)| (1.95996): sd =
  // sqrt(p (1-p) / N) / (2 phi(1.96)) = 0.0059 sigma; the mean: sigma / sqrt(N) = 0.0032.
  constexpr double kRmsTol = 5 * 0.0022 * kSigma;
  constexpr double kP95Tol = 5 * 0.0059 * kSigma;
  constexpr double kMeanTol = 5 * 0.0032 * kSigma;
  constexpr double kP95OfHalfNormal = 1.959964;
  // A large circle: curvature adds a^2 / 2R = 0.0005 mm for along-track noise a = 1 mm.
  const Trajectory plan = td::plan_along(td::circle(1000.0), 0.0, 2.0 * M_PI, kFeed, kPlanDt);
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, kSigma), turn(0.0, kSigmaTheta);
  std::vector<td::SynthRow> rows;
  const double end = plan.rows.back().t;
  for (int i = 0; i < kRows; ++i) {
    const double t = end * i / (kRows - 1);
    td::Pose p = td::plan_pose(plan, t);
    p.x += noise(rng);
    p.y += noise(rng);
    p.theta += turn(rng);
    rows.push_back({t, p});
  }
  const DiffResult r = run_diff(plan, log_of(rows));
  EXPECT_NEAR(r.overall.cross_track.rms, kSigma, kRmsTol);
  EXPECT_NEAR(r.overall.cross_track.p95, kP95OfHalfNormal * kSigma, kP95Tol);
  EXPECT_NEAR(r.overall.cross_track.mean, 0.0, kMeanTol);
  EXPECT_NEAR(r.overall.heading.rms, kSigmaTheta, 5 * 0.0022 * kSigmaTheta);
  // Along-track noise moves the match by a, so lag is a / feed, less the reference (the median
  // over the first second, 424 rows here: sd 1.25 / sqrt(424) = 0.06 of a / feed, which adds
  // at most 1 % in quadrature at five sd).
  EXPECT_NEAR(r.overall.along_track.rms, kSigma / kFeed, (5 * 0.0022 + 0.01) * kSigma / kFeed);
}

TEST(DiffKnownAnswers, FigureEightIsMatchedToTheRightPassAtItsCrossing) {
  const Trajectory plan = td::plan_along(td::figure_eight(300.0), 0.0, 2.0 * M_PI, kFeed, kPlanDt);
  // 1 mm to the left all the way: at the crossing the other pass is nearer than 1 mm.
  const DiffResult r = run_diff(plan, log_of(follow(plan, 0.0, 1.0)));
  EXPECT_NEAR(r.overall.cross_track.max, 1.0, kKnownMm);
  EXPECT_NEAR(r.overall.cross_track.mean, 1.0, kKnownMm);
  EXPECT_LT(r.overall.heading.max, kKnownRad);
  EXPECT_LT(r.overall.along_track.max, kKnownS);
  for (const auto& m : r.matches) ASSERT_GT(m.cross_track, 1.0 - kKnownMm) << "at t " << m.plan_t;
}

TEST(DiffKnownAnswers, SecondLapOfOneCircleIsNotMatchedToTheFirst) {
  const Trajectory plan = td::plan_along(td::circle(150.0), 0.0, 4.0 * M_PI, kFeed, kPlanDt);
  const DiffResult r = run_diff(plan, log_of(follow(plan)));
  EXPECT_LT(r.overall.cross_track.max, kKnownMm);
  EXPECT_LT(r.overall.along_track.max, kKnownS);
  EXPECT_NEAR(r.coverage.fraction, 1.0, 1e-3);
  EXPECT_TRUE(r.radial.has_value());
}

// Forward 100 mm, a 2 s stop, back 60 mm along the kerf (heading kept), as kerf plan does
// for an interior section; the robot does the same on time.
Trajectory retrace_plan() {
  Trajectory plan;
  plan.meta = td::synthetic_meta(kFeed, kPlanDt);
  const double v = 20.0;
  auto add = [&](double t, double x, double vel, int dir) {
    kerf::formats::TrajectoryRow r;
    r.t = t;
    r.x = x;
    r.y = 0.0;
    r.theta = 0.0;
    r.v = vel;
    r.dir = dir;
    r.kind = 'I';
    r.section = 2;
    plan.rows.push_back(r);
  };
  double t = 0.0;
  for (int i = 0; i <= 100; ++i, t += 0.05) add(t, v * 0.05 * i, v, 1);  // to x = 100
  for (int i = 0; i < 40; ++i, t += 0.05) add(t, 100.0, 0.0, 0);         // the stop
  for (int i = 1; i <= 60; ++i, t += 0.05) add(t, 100.0 - v * 0.05 * i, -v, -1);
  return plan;
}

TEST(DiffKnownAnswers, ReverseAlongTheKerfAndThePlannedStopKeepTheLag) {
  const Trajectory plan = retrace_plan();
  const DiffResult r = run_diff(plan, log_of(follow(plan, 3.0)));
  EXPECT_LT(r.overall.cross_track.max, kKnownMm);
  EXPECT_LT(r.overall.along_track.max, kKnownS);
  EXPECT_GT(r.reverse.cross_track.rows, 40u);
  EXPECT_GT(r.forward.cross_track.rows, 80u);
  EXPECT_LT(r.reverse.along_track.max, kKnownS);
  // The end of the reverse move is matched to it, not to the forward pass beneath it.
  EXPECT_NEAR(r.matches.back().plan_t, plan.rows.back().t, kKnownS);
}

// A saw-tooth section: teeth 6 mm in and out along one line, each with a 2 s stop at both
// ends, so every pass lies on the last. The robot keeps time but stops 0.5 mm short of every
// tip: the nearest point is then on the approach, seconds before the stop it waits at. It
// must still be matched to the stop, and to the right tooth when it moves on.
TEST(DiffKnownAnswers, SawToothTeethAreMatchedToTheirOwnPasses) {
  Trajectory plan;
  plan.meta = td::synthetic_meta(kFeed, kPlanDt);
  const double v = 20.0, tooth = 6.0, stop = 2.0;
  double t = 0.0, x = 0.0;
  auto add = [&](double vel, int dir) {
    kerf::formats::TrajectoryRow r;
    r.t = t;
    r.x = x;
    r.v = vel;
    r.dir = dir;
    r.kind = 'S';
    r.section = 4;
    plan.rows.push_back(r);
    t += kPlanDt;
  };
  add(0.0, 0);
  for (int k = 0; k < 6; ++k)
    for (const int dir : {1, -1}) {
      for (int i = 0; i < static_cast<int>(tooth / (v * kPlanDt)); ++i) {
        x += dir * v * kPlanDt;
        add(dir * v, dir);
      }
      for (int i = 0; i < static_cast<int>(stop / kPlanDt); ++i) add(0.0, 0);
    }
  std::vector<td::SynthRow> rows = follow(plan);
  for (td::SynthRow& r : rows)
    if (r.pose.x > tooth - 0.5) r.pose.x = tooth - 0.5;  // short of every tip
  const DiffResult r = run_diff(plan, log_of(rows));
  // Matched to the stop at the tip, the robot is 0.5 mm from it; never further.
  EXPECT_LT(r.overall.cross_track.max, 0.5 + kKnownMm);
  // The lag is the time the robot is short of the tip by, at most the time to stop there
  // (1.5 s of filter, see docs/diff.md), never a tooth's (4.6 s).
  EXPECT_LT(r.overall.along_track.max, 1.5);
  EXPECT_NEAR(r.matches.back().lag, 0.0, kKnownS);
  EXPECT_NEAR(r.coverage.reached_mm, 12.0 * tooth, kKnownMm);
}

TEST(DiffKnownAnswers, RobotThatStopsHalfwayCoversHalfThePlan) {
  const Trajectory plan = td::plan_along(td::circle(200.0), 0.0, 2.0 * M_PI, kFeed, kPlanDt);
  std::vector<td::SynthRow> rows = follow(plan);
  rows.resize(rows.size() / 2);
  const DiffResult r = run_diff(plan, log_of(rows));
  EXPECT_NEAR(r.coverage.fraction, 0.5, 0.01);
  EXPECT_NEAR(r.coverage.reached_mm, 0.5 * r.coverage.planned_mm, 2.0);
  EXPECT_FALSE(r.time.arrived);
}

// A resumed run: the log starts two thirds of the way through a long plan, 300 mm from
// where the plan starts. It is matched where it is, and covers the last third.
TEST(DiffKnownAnswers, ALogThatStartsPartWayIsMatchedWhereItIs) {
  const Trajectory plan = td::plan_along([](double u) { return td::Pose{u, 0.3 * u, 0.0}; }, 0.0, 3000.0, kFeed, kPlanDt);
  std::vector<td::SynthRow> rows = follow(plan, 0.0, 0.5);
  rows.erase(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(2 * rows.size() / 3));
  const DiffResult r = run_diff(plan, log_of(rows));
  EXPECT_NEAR(r.overall.cross_track.max, 0.5, kKnownMm);
  EXPECT_LT(r.overall.along_track.max, kKnownS);
  EXPECT_NEAR(r.coverage.fraction, 1.0 / 3.0, 0.01);
  EXPECT_TRUE(r.time.arrived);
}

// Section 0 (O) tracked 1 mm left, a link on it, section 1 (I) from 2 to 3 mm right.
TEST(DiffFigures, PerSectionAndPerKind) {
  Trajectory a = td::plan_along([](double u) { return td::Pose{u, 0.0, 0.0}; }, 0.0, 300.0, kFeed, kPlanDt, 'O', 0);
  const Trajectory link =
      td::plan_along([](double u) { return td::Pose{300.0 + u, 0.0, 0.0}; }, 0.0, 100.0, kFeed, kPlanDt, 'L', -1);
  const Trajectory b =
      td::plan_along([](double u) { return td::Pose{400.0 + u, 0.0, 0.0}; }, 0.0, 300.0, kFeed, kPlanDt, 'I', 1);
  Trajectory plan = a;
  for (const Trajectory* part : {&link, &b}) {
    const double t0 = plan.rows.back().t + kPlanDt;
    for (size_t i = 1; i < part->rows.size(); ++i) {
      auto row = part->rows[i];
      row.t += t0;
      row.dir = 1;
      plan.rows.push_back(row);
    }
  }
  std::vector<td::SynthRow> rows = follow(plan);
  for (td::SynthRow& s : rows)
    s.pose.y = s.pose.x < 300.0 ? 1.0 : s.pose.x < 400.0 ? 0.0 : -2.0 - (s.pose.x - 400.0) / 300.0;
  const DiffResult r = run_diff(plan, log_of(rows));
  ASSERT_EQ(r.sections.size(), 2u);
  EXPECT_EQ(r.sections[0].id, 0);
  EXPECT_EQ(r.sections[0].kind, 'O');
  EXPECT_NEAR(r.sections[0].errors.cross_track.max, 1.0, kKnownMm);
  EXPECT_NEAR(r.sections[0].errors.cross_track.mean, 1.0, kKnownMm);
  EXPECT_EQ(r.sections[1].kind, 'I');
  EXPECT_NEAR(r.sections[1].errors.cross_track.max, 3.0, kKnownMm);
  EXPECT_NEAR(r.sections[1].errors.cross_track.mean, -2.5, kKnownMm);
  ASSERT_EQ(r.kinds.size(), 3u);  // O, I, L in that order
  EXPECT_EQ(r.kinds[0].kind, 'O');
  EXPECT_EQ(r.kinds[1].kind, 'I');
  EXPECT_EQ(r.kinds[2].kind, 'L');
  EXPECT_NEAR(r.overall.cross_track.max, 3.0, kKnownMm);
  EXPECT_FALSE(r.radial.has_value());  // a straight path is no circle
  ASSERT_FALSE(r.worst.empty());
  EXPECT_NEAR(r.worst.front().cross_track, -3.0, kKnownMm);
  EXPECT_EQ(r.worst.front().section, 1);
  for (size_t i = 1; i < r.worst.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      EXPECT_GE(std::hypot(r.worst[i].x - r.worst[j].x, r.worst[i].y - r.worst[j].y), 10.0);
}

TEST(DiffFigures, RunLogStatusesStopsAndSolveTimes) {
  const Trajectory plan = td::plan_along(td::circle(200.0), 0.0, M_PI, kFeed, kPlanDt);
  std::vector<td::SynthRow> rows = follow(plan);
  rows.resize(100);
  for (size_t i = 0; i < rows.size(); ++i) rows[i].solve_ms = static_cast<double>(i + 1);  // 1..100 ms
  rows[10].status = rows[20].status = rows[30].status = "solve_failed";
  rows[0].status = "waiting";
  rows[0].solve_ms = 0.0;
  rows[1].solve_ms = 100.0;  // 1..100 again, without row 0's
  rows.back().status = "pose_stale";
  rows.back().solve_ms = NAN;
  Log log = log_of(rows, kerf::diff::LogKind::Run);
  log.stops.push_back({"pose_stale", "no pose for 0.50 s"});
  const DiffResult r = run_diff(plan, log);
  ASSERT_TRUE(r.run.has_value());
  const auto count = [&](kerf::diff::RunStatus s) { return r.run->statuses[static_cast<size_t>(s)]; };
  EXPECT_EQ(count(kerf::diff::RunStatus::Ok), 95u);
  EXPECT_EQ(count(kerf::diff::RunStatus::SolveFailed), 3u);
  EXPECT_EQ(count(kerf::diff::RunStatus::Waiting), 1u);
  EXPECT_EQ(count(kerf::diff::RunStatus::PoseStale), 1u);
  ASSERT_EQ(r.run->stops.size(), 1u);
  EXPECT_EQ(r.run->stops[0].reason, "pose_stale");
  // Solves: rows 1..98 hold 100 and 3..99 ms: 98 values, all but row 0 (waiting) and the stop.
  EXPECT_EQ(r.run->solves, 98u);
  std::vector<double> v;
  for (size_t i = 1; i + 1 < rows.size(); ++i) v.push_back(rows[i].solve_ms);
  EXPECT_DOUBLE_EQ(r.run->solve_p50_ms, kerf::diff::quantile(v, 0.5));
  EXPECT_NEAR(r.run->solve_p50_ms, 51.5, 1e-9);  // the median of 3..99 and 100 (98 values)
  EXPECT_NEAR(r.run->solve_p99_ms, 99.03, 1e-9);
}

TEST(DiffFigures, QuantileIsLinearBetweenOrderStatistics) {
  std::vector<double> v = {5, 1, 4, 2, 3};
  EXPECT_DOUBLE_EQ(kerf::diff::quantile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(kerf::diff::quantile(v, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(kerf::diff::quantile(v, 1.0), 5.0);
  std::vector<double> none;
  EXPECT_DOUBLE_EQ(kerf::diff::quantile(none, 0.5), 0.0);
}

TEST(DiffFigures, CircleFitFindsCirclesOnly) {
  std::vector<kerf::diff::XY> ring, arc, square;
  for (int i = 0; i < 360; ++i) {
    const double a = i * M_PI / 180.0;
    ring.push_back({1000.0 + 50.0 * std::cos(a), -700.0 + 50.0 * std::sin(a)});
    if (i < 180) arc.push_back(ring.back());
  }
  for (int i = 0; i < 100; ++i) {
    square.push_back({i * 1.0, 0.0});
    square.push_back({100.0, i * 1.0});
    square.push_back({100.0 - i, 100.0});
    square.push_back({0.0, 100.0 - i});
  }
  const auto c = kerf::diff::as_one_circle(ring, kerf::diff::kCircleToleranceMm);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->cx, 1000.0, 1e-6);
  EXPECT_NEAR(c->cy, -700.0, 1e-6);
  EXPECT_NEAR(c->radius, 50.0, 1e-6);
  EXPECT_FALSE(kerf::diff::as_one_circle(arc, kerf::diff::kCircleToleranceMm).has_value());
  EXPECT_FALSE(kerf::diff::as_one_circle(square, kerf::diff::kCircleToleranceMm).has_value());
}

TEST(DiffFigures, RowsWithoutAPoseAreSkippedAndSaidSo) {
  const Trajectory plan = td::plan_along(td::circle(200.0), 0.0, M_PI, kFeed, kPlanDt);
  Log log = log_of(follow(plan), kerf::diff::LogKind::Run);
  log.rows[0].x = log.rows[1].x = NAN;
  const DiffResult r = run_diff(plan, log);
  EXPECT_EQ(r.matched_rows, r.log_rows - 2);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("no pose"), std::string::npos);
}

}  // namespace
