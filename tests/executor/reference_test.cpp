// The reference: interpolation by time, horizon, feed-forward, cross-track; and the
// reference clock that waits for a lagging robot and holds at planned stops.
#include <gtest/gtest.h>

#include <cmath>

#include "executor/progress_clock.hpp"
#include "executor/reference.hpp"

using namespace kerf::executor;
using kerf::formats::Trajectory;
using kerf::formats::TrajectoryRow;

namespace {

// Straight along +x at 20 mm/s for 1 s, a 1 s stop, then back (reversing) for 1 s.
Trajectory line_with_reversal() {
  Trajectory t;
  t.meta.rmin = 127;
  t.meta.dt = 0.5;
  auto row = [](double time, double x, double v, int dir) {
    TrajectoryRow r;
    r.t = time, r.x = x, r.v = v, r.dir = dir, r.section = 3, r.kind = 'O';
    return r;
  };
  t.rows = {row(0, 0, 20, 1), row(0.5, 10, 20, 1), row(1.0, 20, 0, 0), row(2.0, 20, 0, 0),
            row(2.5, 10, -20, -1), row(3.0, 0, -20, -1)};
  return t;
}

}  // namespace

TEST(RunReference, FeedForwardSplitsSpeedOverTheWheels) {
  const WheelSpeeds w = feed_forward(20.0, 1.0 / 129.0, 258.0);  // turning left about the left wheel
  EXPECT_NEAR(w.left, 0.0, 1e-12);
  EXPECT_NEAR(w.right, 40.0, 1e-12);
  const WheelSpeeds back = feed_forward(-10.0, 0.0, 258.0);
  EXPECT_DOUBLE_EQ(back.left, -10.0);
  EXPECT_DOUBLE_EQ(back.right, -10.0);
}

TEST(RunReference, InterpolatesByTime) {
  const Reference ref(line_with_reversal(), 258.0);
  const ReferenceSample s = ref.at(0.25);
  EXPECT_DOUBLE_EQ(s.pose.x, 5.0);
  EXPECT_EQ(s.motion, Motion::Forward);
  EXPECT_EQ(s.section, 3);
  EXPECT_EQ(ref.at(1.5).motion, Motion::Stopped);
  EXPECT_EQ(ref.at(2.75).motion, Motion::Reverse);
  EXPECT_DOUBLE_EQ(ref.at(2.75).pose.x, 5.0);
  EXPECT_DOUBLE_EQ(ref.at(-1).pose.x, 0.0);   // clamped before the start
  EXPECT_DOUBLE_EQ(ref.at(99).pose.x, 0.0);   // and after the end
}

TEST(RunReference, FindsThePlannedStop) {
  const Reference ref(line_with_reversal(), 258.0);
  ASSERT_EQ(ref.stops().size(), 1u);
  EXPECT_DOUBLE_EQ(ref.stops()[0].t0, 1.0);
  EXPECT_DOUBLE_EQ(ref.stops()[0].t1, 2.0);
  EXPECT_NE(ref.stop_at(1.5), nullptr);
  EXPECT_EQ(ref.stop_at(0.5), nullptr);
}

TEST(RunReference, HorizonStepsEndWhereTheyShould) {
  const Reference ref(line_with_reversal(), 258.0);
  const auto h = ref.horizon(0.0, 0.25, 12);
  ASSERT_EQ(h.size(), 12u);
  EXPECT_DOUBLE_EQ(h[0].pose.x, 5.0);
  EXPECT_EQ(h[0].motion, Motion::Forward);
  EXPECT_NEAR(h[0].ff.left, 20.0, 1e-12);
  EXPECT_EQ(h[5].motion, Motion::Stopped);  // [1.25, 1.5] lies inside the stop
  EXPECT_DOUBLE_EQ(h[5].ff.left, 0.0);
  EXPECT_EQ(h[9].motion, Motion::Reverse);  // [2.25, 2.5]
  EXPECT_LT(h[9].ff.left, 0.0);
}

TEST(RunReference, CrossTrackIsSignedLeftPositive) {
  const Reference ref(line_with_reversal(), 258.0);
  EXPECT_NEAR(ref.cross_track({7, 2.5, 0}, 0.35, 1.0), 2.5, 1e-12);
  EXPECT_NEAR(ref.cross_track({7, -1.5, 0}, 0.35, 1.0), -1.5, 1e-12);
}

TEST(RunProgressClock, RateFallsWithLag) {
  EXPECT_DOUBLE_EQ(progress_rate(0.0, 2.0, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(progress_rate(-5.0, 2.0, 10.0), 1.0);  // ahead: no hurry to slow down
  EXPECT_DOUBLE_EQ(progress_rate(6.0, 2.0, 10.0), 0.5);
  EXPECT_DOUBLE_EQ(progress_rate(10.0, 2.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(progress_rate(30.0, 2.0, 10.0), 0.0);
}

TEST(RunProgressClock, RunsAtRateOneOnTrackAndWaitsForALaggingRobot) {
  const Reference ref(line_with_reversal(), 258.0);
  ControlSettings s;
  ProgressClock clock(ref, s, 0.0);
  // On track: the robot is where the reference is.
  EXPECT_EQ(clock.advance(0.1, {0, 0, 0}, 20), ClockStatus::Ok);
  EXPECT_DOUBLE_EQ(clock.progress(), 0.1);
  // The robot stays at x = 0 while the reference is at 2 mm, then 6 mm ahead: slower, then still.
  clock.advance(0.2, {0, 0, 0}, 0.5);  // lag 2 mm: still rate 1
  EXPECT_DOUBLE_EQ(clock.progress(), 0.3);
  EXPECT_EQ(clock.advance(0.1, {0, 0, 0}, 0.5), ClockStatus::Waiting);  // lag 6 mm: rate 0.5
  EXPECT_NEAR(clock.progress(), 0.35, 1e-12);
  EXPECT_NEAR(clock.lag(), 6.0, 1e-12);
  ProgressClock stuck(ref, s, 0.5);  // reference 10 mm ahead of a robot at 0
  EXPECT_EQ(stuck.advance(0.1, {0, 0, 0}, 0.0), ClockStatus::Waiting);
  EXPECT_DOUBLE_EQ(stuck.progress(), 0.5);
}

TEST(RunProgressClock, HoldsAtAPlannedStopUntilTheRobotSettles) {
  const Reference ref(line_with_reversal(), 258.0);
  ControlSettings s;
  s.settle_timeout = 0.5;
  ProgressClock clock(ref, s, 1.5);
  const Pose2 at_stop{20, 0, 0};
  EXPECT_EQ(clock.advance(0.4, at_stop, 10.0), ClockStatus::Hold);
  EXPECT_DOUBLE_EQ(clock.progress(), 1.9);
  EXPECT_EQ(clock.advance(0.4, at_stop, 10.0), ClockStatus::Hold);  // still moving: held at the end
  EXPECT_DOUBLE_EQ(clock.progress(), 2.0);
  clock.advance(0.1, at_stop, 0.5);  // settled: leaves the stop
  EXPECT_GT(clock.progress(), 2.0);
  // Reversing: lag is measured against the direction of travel.
  ProgressClock back(ref, s, 2.5);
  back.advance(0.1, {13, 0, 0}, 20.0);  // reference at 10, robot at 13, travelling to -x: 3 mm behind
  EXPECT_NEAR(back.lag(), 3.0, 1e-12);
}

TEST(RunProgressClock, EndsOnceTheRobotSettlesAtTheEnd) {
  const Reference ref(line_with_reversal(), 258.0);
  ControlSettings s;
  ProgressClock clock(ref, s, 2.95);
  EXPECT_NE(clock.advance(0.1, {0, 0, 0}, 5.0), ClockStatus::Done);
  EXPECT_DOUBLE_EQ(clock.progress(), 3.0);
  EXPECT_EQ(clock.advance(0.05, {0, 0, 0}, 5.0), ClockStatus::Hold);
  EXPECT_EQ(clock.advance(0.05, {0, 0, 0}, 0.1), ClockStatus::Done);
}

TEST(RunProgressClock, ARobotStillDuringTheStopLeavesOnTimeEvenIfAWheelStartsEarly) {
  // A wheel's reversal command goes out during the stop; when its pause ends the robot
  // moves a little before the stop's end. It stood still earlier: no waiting at the end.
  const Reference ref(line_with_reversal(), 258.0);
  ControlSettings s;
  ProgressClock clock(ref, s, 1.0);
  const Pose2 at_stop{20, 0, 0};
  clock.advance(0.5, at_stop, 0.2);                 // still
  EXPECT_EQ(clock.advance(0.45, at_stop, 8.0), ClockStatus::Hold);  // moving again, 1.95
  clock.advance(0.1, at_stop, 8.0);
  EXPECT_GT(clock.progress(), 2.0);
}
