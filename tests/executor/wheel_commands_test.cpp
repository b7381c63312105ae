// The wheel-command layer: the calibration's inverse, error-diffusion rounding, no
// unplanned reversals, the early reversal command at planned stops, the estimator, and the
// observer that feeds it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "executor/wheel_commands.hpp"
#include "executor/wheel_observer.hpp"

using namespace kerf::executor;

namespace {
ControlSettings paper_settings() { return ControlSettings{}; }  // the authors' calibration
}  // namespace

TEST(RunWheelCommands, CalibrationModel) {
  const WheelCalibration c{0.855, -1.889, 5.0};
  EXPECT_DOUBLE_EQ(c.actual(0), 0.0);
  EXPECT_DOUBLE_EQ(c.actual(4), 0.0);  // inside the dead band
  EXPECT_NEAR(c.actual(30), 0.855 * 30 - 1.889, 1e-12);
  EXPECT_NEAR(c.actual(-30), -0.855 * 30 - 1.889, 1e-12);
}

TEST(RunWheelCommands, InvertsTheCalibrationToTheNearestInteger) {
  WheelCommandLayer layer(paper_settings(), kerf::formats::DwellLaw{});
  const WheelCommand c = layer.command({26.6, 26.6}, {26.6, 26.6});
  // (26.6 + 1.889) / 0.855 = 33.3 -> 33; (26.6 + 0.611) / 0.7337 = 37.09 -> 37.
  EXPECT_EQ(c.left, 33);
  EXPECT_EQ(c.right, 37);
  EXPECT_NEAR(c.expected.left, 0.855 * 33 - 1.889, 1e-12);
}

TEST(RunWheelCommands, ErrorDiffusionDeliversTheMeanSpeed) {
  WheelCommandLayer layer(paper_settings(), kerf::formats::DwellLaw{});
  // 1.2 mm/s is below the slowest speed a wheel can turn (about 2.4 mm/s left): the mean
  // over many periods must still come out right.
  double sum_left = 0, sum_right = 0;
  constexpr int kPeriods = 400;
  for (int i = 0; i < kPeriods; ++i) {
    const WheelCommand c = layer.command({1.2, 13.7}, {1.2, 13.7});
    EXPECT_GE(c.left, 0);
    sum_left += c.expected.left;
    sum_right += c.expected.right;
  }
  EXPECT_NEAR(sum_left / kPeriods, 1.2, 0.05);
  EXPECT_NEAR(sum_right / kPeriods, 13.7, 0.05);
}

TEST(RunWheelCommands, NeverTurnsAWheelAgainstItsPlannedDirection) {
  WheelCommandLayer layer(paper_settings(), kerf::formats::DwellLaw{});
  layer.command({20, 20}, {20, 20});
  // The MPC asks the left wheel to back up a little while the plan has it going forward.
  const WheelCommand c = layer.command({-3.0, 25}, {0.4, 20});
  EXPECT_EQ(c.left, 0);
  EXPECT_GT(c.right, 0);
  EXPECT_EQ(layer.direction(0), 1);  // no reversal started
  // A planned stop of a wheel: zero.
  EXPECT_EQ(layer.command({2.0, 2.0}, {0.0, 0.0}).left, 0);
}

TEST(RunWheelCommands, PrearmsAReversalSoItsPauseEndsWithTheStop) {
  const kerf::formats::DwellLaw dwell;  // 2 s below 17.5 mm/s, else 1.377 - 0.021 v
  ControlSettings s = paper_settings();
  s.command_latency = 0.0;
  WheelCommandLayer layer(s, dwell);
  layer.command({20, 20}, {20, 20});  // both wheels have turned forward
  // Going backwards after the stop: 3 s left is too early for any pause.
  WheelCommand c = layer.hold(3.0, {-26.6, -26.6});
  EXPECT_EQ(c.left, 0);
  EXPECT_EQ(c.right, 0);
  // 2 s left: the slow pause fits exactly, at a speed below 17.5 mm/s, backwards.
  c = layer.hold(1.99, {-26.6, -26.6});
  EXPECT_LT(c.left, 0);
  EXPECT_LT(c.right, 0);
  const WheelCalibration cal = layer.calibration(0);
  EXPECT_LT(std::abs(cal.actual(c.left)), dwell.slow_below);
  // The motor still turns forward until the pause is served.
  EXPECT_EQ(layer.direction(0), 1);
  EXPECT_EQ(layer.reversing(0), -1);
  // It keeps the same command while the pause runs (its clock runs only while commanded),
  // then the wheel has reversed and waits at zero for the stop's end.
  const double step = s.step;
  int held = 1;
  for (double left = 1.99 - step; left > 0.0; left -= step) {
    const WheelCommand again = layer.hold(left, {-26.6, -26.6});
    if (again.left == 0) break;
    EXPECT_EQ(again.left, c.left);
    ++held;
  }
  EXPECT_NEAR(held * step, dwell.slow, step + 1e-9);
  EXPECT_EQ(layer.direction(0), -1);
  EXPECT_EQ(layer.reversing(0), 0);
  // No reversal, no early command: a wheel that goes on the way it went.
  WheelCommandLayer fwd(s, dwell);
  fwd.command({20, 20}, {20, 20});
  EXPECT_EQ(fwd.hold(0.5, {26.6, 26.6}).left, 0);
}

// The robot's reversal pause, as the layer keeps track of it: served only while the wheel is
// commanded the new way, dropped by a command the old way, none before the first motion.
TEST(RunWheelReversal, ThePauseRunsOnlyWhileCommandedTheNewWay) {
  const kerf::formats::DwellLaw dwell;
  constexpr double kStep = 0.05;
  WheelReversal r(dwell);
  r.sent(10.0, kStep);
  EXPECT_EQ(r.committed(), 1);  // a first motion takes no pause
  r.sent(-10.0, kStep);          // 10 mm/s: the slow branch, 2 s
  EXPECT_EQ(r.committed(), 1);
  EXPECT_EQ(r.pending(), -1);
  EXPECT_NEAR(r.pause_left(), dwell.slow - kStep, 1e-12);
  for (int i = 0; i < 10; ++i) r.sent(0.0, kStep);  // zero: the clock stops
  EXPECT_NEAR(r.pause_left(), dwell.slow - kStep, 1e-12);
  r.sent(8.0, kStep);  // the old way: the wheel never reversed
  EXPECT_EQ(r.committed(), 1);
  EXPECT_EQ(r.pending(), 0);
  const int periods = static_cast<int>(std::ceil(dwell.slow / kStep - 1e-9));
  for (int i = 0; i < periods; ++i) r.sent(-10.0, kStep);
  EXPECT_EQ(r.committed(), -1);
  EXPECT_EQ(r.pending(), 0);
}

// The cardioid's cusp: the inner wheel of an Rmin arc is planned a fraction of a mm/s
// backwards for a short move forward (0.14 mm in all), then forwards while the robot backs
// out. Reversing it for that would leave a pause half served and, later, an "early" command
// that turns the wheel at once during a stop. It is held still instead, and nothing is sent
// during the stop. A long Rmin link's inner wheel (4 mm backwards) is reversed.
static_assert(kMinReversalTravel < 4.0, "the link below must be worth its reversal");
TEST(RunWheelCommands, ASlowInnerWheelIsNotReversedAndTurnsNothingDuringTheStop) {
  WheelCommandLayer layer(paper_settings(), kerf::formats::DwellLaw{});
  for (int i = 0; i < 10; ++i) layer.command({20, 20}, {20, 20});
  constexpr double kStep = 0.05;
  constexpr int kForward = 12;  // 0.6 s
  for (int i = 0; i < kForward; ++i) {
    const double left_ahead = -0.24 * kStep * (kForward - i);
    ASSERT_LT(std::abs(left_ahead), kMinReversalTravel);
    const WheelCommand c = layer.command({-0.24, 31.3}, {-0.24, 31.3}, {left_ahead, 31.3 * kStep * (kForward - i)});
    EXPECT_EQ(c.left, 0) << i;
  }
  EXPECT_EQ(layer.direction(0), 1);
  EXPECT_EQ(layer.reversing(0), 0);
  // The stop before backing out: the left wheel will turn +3.4 mm, its way already.
  for (double left = 2.0; left > 0.0; left -= kStep) {
    const WheelCommand c = layer.hold(left, {3.4, -430.0});
    EXPECT_EQ(c.left, 0) << left;
  }
  // The same slow speed for a long way is worth the reversal.
  const WheelCommand link = layer.command({-0.4, 53.0}, {-0.4, 53.0}, {-4.0, 530.0});
  EXPECT_LT(link.left, 0);
  EXPECT_EQ(layer.reversing(0), -1);
  EXPECT_EQ(link.expected.left, 0.0);  // it does not move while the pause is served
}

TEST(RunWheelCommands, ShortStopUsesTheLinearBranchOfThePause) {
  const kerf::formats::DwellLaw dwell;
  ControlSettings s = paper_settings();
  s.command_latency = 0.0;
  WheelCommandLayer layer(s, dwell);
  layer.command({20, 20}, {20, 20});
  // 0.82 s left: the pause of a wheel starting at 26.6 mm/s is 1.377 - 0.021 * 26.6 = 0.818 s.
  const WheelCommand c = layer.hold(0.8184, {-26.6, -26.6});
  ASSERT_LT(c.left, 0);
  const double speed = std::abs(layer.calibration(0).actual(c.left));
  EXPECT_NEAR(dwell.at(speed), 0.8184, 0.03);  // within one mm/s of command resolution
}

TEST(RunWheelCommands, EstimatorFindsAWrongGain) {
  // The motor's true gain is 10 % above the profile's; the offset is right.
  WheelEstimator est({0.855, -1.889, 5.0});
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> cmd(20.0, 60.0);
  for (int i = 0; i < 2000; ++i) {
    const double c = cmd(rng);
    est.update(c, 0.9405 * c - 1.889 + noise(rng));
  }
  // What matters is the speed predicted for a command: with 1 mm/s of noise and about 200
  // measurements remembered, within a few tenths of a mm/s across the range.
  for (int c : {25, 40, 55}) EXPECT_NEAR(est.calibration().actual(c), 0.9405 * c - 1.889, 0.4) << c;
  EXPECT_NEAR(est.calibration().gain, 0.9405, 0.03);
  EXPECT_GT(est.updates(), 1900);
}

TEST(RunWheelCommands, EstimatorIgnoresOutliers) {
  WheelEstimator est({0.855, -1.889, 5.0});
  for (int i = 0; i < 100; ++i) est.update(30.0, 0.0);  // a stalled wheel: not calibration data
  EXPECT_DOUBLE_EQ(est.calibration().gain, 0.855);
  EXPECT_EQ(est.updates(), 0);
}

TEST(RunWheelCommands, EstimatorComesBackFromAWrongEstimate) {
  // Measurements that each pass the gate walk the right gain 20 % low (a start-up transient
  // did this on the 40 mm circle); the motor's true speeds then lie more than the gate from
  // the estimate, but on the prior, and must still be taken.
  const WheelCalibration prior{0.7337, -0.611, 5.0};
  WheelEstimator est(prior);
  for (int i = 0; i < 40 && est.calibration().gain > 0.6; ++i) est.update(100.0, est.calibration().actual(100) - 7.0);
  ASSERT_LT(est.calibration().gain, 0.62);
  ASSERT_GT(std::abs(prior.actual(160) - est.calibration().actual(160)), 8.0);  // past the gate
  for (int i = 0; i < 200; ++i) est.update(160.0, prior.actual(160));
  EXPECT_NEAR(est.calibration().actual(160), prior.actual(160), 0.5);
}

namespace {
// Poses of a robot on a circle, both wheels steady, on a 100 Hz feed.
std::vector<PoseSample> steady_poses(double from, double to, double left, double right, double wheel_base) {
  std::vector<PoseSample> poses;
  const double v = 0.5 * (left + right), omega = (right - left) / wheel_base;
  for (double t = from; t <= to; t += 0.01) {
    const double theta = omega * t;
    poses.push_back({t, v / omega * std::sin(theta), v / omega * (1.0 - std::cos(theta)), theta});
  }
  return poses;
}
}  // namespace

TEST(RunWheelObserver, AStartFromRestIsAPause) {
  const WheelObserverSettings s{};
  WheelObserver observer(s);
  const double left = -60.0, right = 110.0;
  const double first_allowed = s.quiet_after_pause + s.window + s.delay;
  int measured = 0;
  for (double now = 0.0; now < first_allowed + 1.0; now += 0.05) {
    observer.record(now, static_cast<int>(left), static_cast<int>(right), true);
    const auto poses = steady_poses(std::max(0.0, now - s.window), now, left, right, s.wheel_base);
    const auto obs = observer.observe(now, poses);
    if (!obs) continue;
    EXPECT_GE(now, first_allowed - 1e-9) << "measured while the wheels were starting";
    EXPECT_NEAR(obs->right_measured, right, 0.5);
    EXPECT_NEAR(obs->left_measured, left, 0.5);
    ++measured;
  }
  EXPECT_GT(measured, 10);  // once started, it measures every period
}
