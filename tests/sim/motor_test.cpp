// One wheel's pipeline (dead band, gain and offset, saturation, reversal pause, lag) and the
// pose integration of the two wheels.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/motor.hpp"
#include "sim/robot.hpp"
#include "sim/sensor_packets.hpp"
#include "tests/support/tolerances.hpp"

namespace kerf::sim {
namespace {

constexpr double kDt = 0.001;

MotorProfile left_wheel() { return SimProfile{}.left; }

// Runs the wheel for `seconds` at one command; returns the speed at the end.
double run(WheelMotor& m, double seconds, double command, bool enabled = true, bool stalled = false) {
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < steps; ++i) m.step(kDt, command, enabled, stalled);
  return m.speed();
}

TEST(SimMotor, DeadBand) {
  const MotorProfile p = left_wheel();
  WheelMotor m(p);
  EXPECT_EQ(m.target_for(p.dead_band - 1), 0.0);
  EXPECT_EQ(m.target_for(-(p.dead_band - 1)), 0.0);
  EXPECT_NE(m.target_for(p.dead_band), 0.0);
  EXPECT_EQ(run(m, 1.0, p.dead_band - 1), 0.0);
}

TEST(SimMotor, GainAndOffset) {
  const MotorProfile p = left_wheel();
  WheelMotor m(p);
  EXPECT_DOUBLE_EQ(m.target_for(100), 0.855 * 100 - 1.889);
  EXPECT_DOUBLE_EQ(m.target_for(-100), -0.855 * 100 - 1.889);
  // Twenty time constants: the lag is done to e^-20 of the step.
  EXPECT_NEAR(run(m, 20 * p.tau, 100), 0.855 * 100 - 1.889, 1e-6);
}

TEST(SimMotor, Saturation) {
  const MotorProfile p = left_wheel();
  WheelMotor m(p);
  EXPECT_EQ(m.target_for(500), p.saturation);
  EXPECT_EQ(m.target_for(-500), -p.saturation);
}

TEST(SimMotor, NotEnabledMeansStill) {
  WheelMotor m(left_wheel());
  EXPECT_EQ(run(m, 1.0, 100, false), 0.0);
}

TEST(SimMotor, LagDecaysExponentially) {
  const MotorProfile p = left_wheel();
  WheelMotor m(p);
  const double v0 = run(m, 1.0, 30);
  EXPECT_NEAR(run(m, 0.1, 0), v0 * std::exp(-0.1 / p.tau), 1e-9);
  // kerf-run counts on a wheel near 25 mm/s being below 1 mm/s within 0.2 s of a zero.
  WheelMotor w(p);
  run(w, 1.0, 32);
  ASSERT_GT(w.speed(), 25.0);
  EXPECT_LT(run(w, 0.2, 0), 1.0);
}

// Seconds from a reversing command until the wheel first turns the new way.
double pause_before_reversal(WheelMotor& m, double command) {
  int steps = 0;
  while (m.step(kDt, command, true, false) * command <= 0 && steps < 10000) ++steps;
  return steps * kDt;
}

TEST(SimMotor, ReversalPauseFollowsTheDwellLaw) {
  const MotorProfile p = left_wheel();
  for (double command : {-10.0, -25.0, -40.0}) {
    WheelMotor m(p);
    run(m, 1.0, 25);
    const double expected = p.reversal_dwell.at(std::abs(m.target_for(command)));
    EXPECT_NEAR(pause_before_reversal(m, command), expected, 1.5 * kDt) << command;
  }
  // Slow reversals pause the law's 2 s; at 25 mm/s 1.377 - 0.021 * 23.264 s.
  WheelMotor m(p);
  run(m, 1.0, 25);
  EXPECT_NEAR(pause_before_reversal(m, -10), 2.0, 1.5 * kDt);
}

TEST(SimMotor, NoPauseWithoutReversal) {
  const MotorProfile p = left_wheel();
  WheelMotor fresh(p);  // a wheel that never moved has no direction to reverse
  EXPECT_NEAR(pause_before_reversal(fresh, -25), 0.0, 1.5 * kDt);
  WheelMotor m(p);
  run(m, 1.0, 25);
  run(m, 1.0, 0);  // a zero target is not a reversal
  EXPECT_FALSE(m.pausing());
  m.step(kDt, 25, true, false);
  EXPECT_GT(m.speed(), 0.0);
  EXPECT_FALSE(m.pausing());
}

TEST(SimMotor, StallHoldsTheWheelDead) {
  WheelMotor m(left_wheel());
  run(m, 1.0, 100);
  EXPECT_EQ(m.step(kDt, 100, true, true), 0.0);
}

// A held wheel reports its overcurrent only while its motor is driven: zero, or a command
// inside the dead band, draws no stall current.
TEST(SimMotor, AStalledWheelOvercurrentsOnlyWhenDriven) {
  Robot robot(SimProfile{}, Pose{});
  robot.start();
  robot.safe();
  Hazards h;
  h.stall_left = true;
  robot.step(kDt, h);
  EXPECT_EQ(robot.sensors().overcurrents, 0);
  robot.drive_direct(0, 3);  // inside the 5 mm/s dead band
  robot.step(kDt, h);
  EXPECT_EQ(robot.sensors().overcurrents, 0);
  robot.drive_direct(0, 50);
  robot.step(kDt, h);
  EXPECT_EQ(robot.sensors().overcurrents, packet::kOvercurrentLeft);
}

TEST(SimIntegration, ConstantWheelsDriveTheClosedFormCircle) {
  const double b = 258.0, ul = 20.0, ur = 30.0;
  const double radius = 0.5 * b * (ur + ul) / (ur - ul);  // 645 mm, centre to the left
  const double omega = (ur - ul) / b;
  Pose p{0, 0, 0};
  const int steps = 60000;  // 60 s: more than a third of a turn
  for (int i = 0; i < steps; ++i) p = advance_pose(p, ul, ur, b, kDt);
  const double tol = steps * test::kSimArcRoundingPerStep * (radius + std::hypot(p.x, p.y));
  const double t = steps * kDt;
  EXPECT_NEAR(std::hypot(p.x, p.y - radius), radius, tol);
  EXPECT_NEAR(p.theta, omega * t, steps * test::kSimArcRoundingPerStep * std::abs(omega * t));
  EXPECT_NEAR(p.x, radius * std::sin(omega * t), tol);
  EXPECT_NEAR(p.y, radius * (1 - std::cos(omega * t)), tol);
}

TEST(SimIntegration, EqualWheelsDriveStraight) {
  Pose p{10, 20, std::numbers::pi / 6};
  for (int i = 0; i < 1000; ++i) p = advance_pose(p, 50, 50, 258, kDt);
  EXPECT_NEAR(p.x, 10 + 50 * std::cos(std::numbers::pi / 6), 1e-9);
  EXPECT_NEAR(p.y, 20 + 50 * std::sin(std::numbers::pi / 6), 1e-9);
  EXPECT_DOUBLE_EQ(p.theta, std::numbers::pi / 6);
}

TEST(SimRobot, PassiveIgnoresDriveAndSafeWheelDropStops) {
  Robot r(SimProfile{}, Pose{});
  EXPECT_FALSE(r.drive_direct(100, 100));  // off
  r.start();
  EXPECT_FALSE(r.drive_direct(100, 100));  // passive
  r.safe();
  EXPECT_TRUE(r.drive_direct(100, 100));
  for (int i = 0; i < 500; ++i) r.step(kDt, Hazards{});
  EXPECT_GT(r.ul(), 50.0);
  Hazards drop;
  drop.drops = 0x0C;
  r.step(kDt, drop);
  EXPECT_EQ(r.mode(), OiMode::Passive);
  EXPECT_EQ(r.ul_cmd(), 0);
  for (int i = 0; i < 1000; ++i) r.step(kDt, drop);  // 20 tau: e^-20 of 84 mm/s
  EXPECT_LT(std::abs(r.ul()), 1e-6);
  EXPECT_EQ(r.sensors().bumps_drops, 0x0C);
}

TEST(SimRobot, FullModeKeepsDrivingOnAWheelDrop) {
  Robot r(SimProfile{}, Pose{});
  r.start();
  r.full();
  r.drive_direct(100, 100);
  Hazards drop;
  drop.drops = 0x04;
  for (int i = 0; i < 500; ++i) r.step(kDt, drop);
  EXPECT_EQ(r.mode(), OiMode::Full);
  EXPECT_GT(r.ur(), 50.0);
}

}  // namespace
}  // namespace kerf::sim
