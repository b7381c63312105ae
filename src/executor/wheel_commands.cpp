#include "executor/wheel_commands.hpp"

#include <algorithm>
#include <cmath>

#include "executor/open_interface.hpp"

namespace kerf::executor {

namespace {

// The rounding may owe at most this much speed (mm/s): enough to spread a dead band of a few
// mm/s over several periods, small enough that an old debt cannot become a lurch.
constexpr double kMaxResidue = 10.0;
// Prior standard deviations of the calibration: the gain is known to a few per cent, the
// offset to a couple of mm/s (the authors' fit); the estimator moves them as data come.
constexpr double kPriorGainSigma = 0.05;
constexpr double kPriorOffsetSigma = 2.0;  // mm/s
// Forgetting per update: one update per control period keeps about 200 periods (10 s at
// 20 Hz) in memory, so a drifting motor is followed within a few turns of a circle.
constexpr double kForgetting = 0.995;
// A measurement this far from the prediction is a fault or a pause, not calibration data.
// It must be this far from the prior's prediction too: a gate around the current estimate
// alone locks a wrong estimate in, refusing every true measurement from then on (seen on the
// 40 mm circle, right gain stuck 20 % low). Pinned by
// RunWheelCommands.EstimatorIgnoresOutliers and EstimatorComesBackFromAWrongEstimate.
constexpr double kOutlier = 8.0;  // mm/s
// An early command's speed stays this far above the pause law's slow_below: the wheel's true
// speed differs from the calibration's by up to a couple of mm/s, and just below slow_below
// the pause is twice as long. Seen on the cardioid without it: a 1 s pause planned at
// 17.5 mm/s took the motor 2 s, it never reversed, and the next stop's early command turned
// the wheel at once (16 mm, a cross-track abort). Pinned by
// RunWheelCommands.ShortStopUsesTheLinearBranchOfThePause.
constexpr double kBranchMargin = 2.0;  // mm/s
// Gains outside this range are not a motor any more: keep the estimate inside it.
constexpr double kMinGain = 0.3, kMaxGain = 3.0;

int sign(double v) { return (v > 0) - (v < 0); }

// The slowest command that turns the wheel `direction` (+1 or -1): the dead band's edge.
int smallest_command(const WheelCalibration& cal, int direction) {
  return direction * std::max(1, static_cast<int>(std::ceil(cal.dead_band)));
}

}  // namespace

double WheelCalibration::actual(int command) const {
  if (command == 0 || std::abs(command) < dead_band) return 0.0;
  return gain * command + offset;
}

WheelEstimator::WheelEstimator(const WheelCalibration& prior)
    : cal_(prior), prior_(prior),
      p_{kPriorGainSigma * kPriorGainSigma, 0.0, 0.0, kPriorOffsetSigma * kPriorOffsetSigma} {}

void WheelEstimator::update(double command, double measured) {
  const double error = measured - (cal_.gain * command + cal_.offset);
  const double prior_error = measured - (prior_.gain * command + prior_.offset);
  if (std::abs(error) > kOutlier && std::abs(prior_error) > kOutlier) return;
  // phi = (command, 1); P phi:
  const double pp0 = p_[0] * command + p_[1];
  const double pp1 = p_[2] * command + p_[3];
  const double denom = kForgetting + command * pp0 + pp1;
  const double k0 = pp0 / denom, k1 = pp1 / denom;
  cal_.gain = std::clamp(cal_.gain + k0 * error, kMinGain, kMaxGain);
  cal_.offset += k1 * error;
  // P = (P - k phi^T P) / lambda, with phi^T P = (pp0, pp1) since P is symmetric.
  std::array<double, 4> p{(p_[0] - k0 * pp0) / kForgetting, (p_[1] - k0 * pp1) / kForgetting,
                          (p_[2] - k1 * pp0) / kForgetting, (p_[3] - k1 * pp1) / kForgetting};
  // Forgetting without excitation would let P grow without bound: never above the prior.
  const double g_cap = kPriorGainSigma * kPriorGainSigma, o_cap = kPriorOffsetSigma * kPriorOffsetSigma;
  const double s = std::max({1.0, p[0] / g_cap, p[3] / o_cap});
  for (double& v : p) v /= s;
  p_ = p;
  ++updates_;
}

WheelCommandLayer::WheelCommandLayer(const ControlSettings& settings, const formats::DwellLaw& dwell)
    : settings_(settings), dwell_(dwell),
      estimators_{WheelEstimator({settings.calibration.left_gain, settings.calibration.left_offset,
                                  settings.calibration.dead_band}),
                  WheelEstimator({settings.calibration.right_gain, settings.calibration.right_offset,
                                  settings.calibration.dead_band})},
      reversal_{WheelReversal(dwell), WheelReversal(dwell)} {}

WheelCalibration WheelCommandLayer::calibration(int wheel) const { return estimators_[wheel].calibration(); }

// Cases, for a wheel planned to turn the way `allowed` = sign(ff):
//   - the plan stops it, or the wanted speed is the other way: zero (no unplanned reversal);
//   - it must reverse first, for a planned speed too slow to be worth it: zero;
//   - it must reverse first: start the reversal, at the speed whose pause is shortest;
//   - its reversal pause is being served: keep it running;
//   - it turns the planned way: the rounded wanted speed.
int WheelCommandLayer::round_wheel(int wheel, double wanted, double ff, double ahead) {
  const int allowed = sign(ff);
  const double target = wanted + residue_[wheel];
  const WheelReversal& r = reversal_[wheel];
  if (allowed == 0 || sign(target) != allowed || !worth_reversing(wheel, allowed * std::abs(ahead))) {
    residue_[wheel] = 0.0;  // what cannot be delivered without a reversal is not owed
    return 0;
  }
  if (r.committed() != 0 && r.committed() != allowed) return serve_reversal(wheel, allowed, target);
  return round_to_command(wheel, allowed, target);
}

// A wheel that does not turn the planned way yet: nothing it is sent moves it until the pause
// is served, so no speed is owed. The pause's length is set by the speed of its first
// command: the fastest early command (prearm_max_speed) gives the shortest pause the profile
// allows it. Later commands only keep the clock running: the wanted speed (at least the
// slowest moving one), which is what the wheel turns at when the pause ends.
int WheelCommandLayer::serve_reversal(int wheel, int allowed, double target) {
  const WheelCalibration cal = calibration(wheel);
  const int smallest = smallest_command(cal, allowed);
  if (reversal_[wheel].pending() == allowed) {
    const int cmd = round_to_command(wheel, allowed, target);
    residue_[wheel] = 0.0;
    return cmd != 0 ? cmd : smallest;
  }
  residue_[wheel] = 0.0;
  const double speed = std::max(std::abs(target), settings_.prearm_max_speed);
  const int cmd = std::clamp(static_cast<int>(std::lround((allowed * speed - cal.offset) / cal.gain)),
                             -oi::kWheelLimit, oi::kWheelLimit);
  return sign(cmd) == allowed && cal.actual(cmd) != 0.0 ? cmd : smallest;
}

int WheelCommandLayer::round_to_command(int wheel, int allowed, double target) {
  const WheelCalibration cal = calibration(wheel);
  // Candidates: stand still, the smallest moving command, the two integers around the
  // inverse of the calibration (all in the allowed direction).
  const int smallest = smallest_command(cal, allowed);
  const double exact = (target - cal.offset) / cal.gain;
  const int lo = static_cast<int>(std::floor(exact)), hi = lo + 1;
  int best = 0;
  double best_err = std::abs(target);
  for (int c : {smallest, lo, hi}) {
    if (sign(c) != allowed || std::abs(c) > oi::kWheelLimit || cal.actual(c) == 0.0) continue;
    const double err = std::abs(target - cal.actual(c));
    if (err < best_err) best = c, best_err = err;
  }
  residue_[wheel] = std::clamp(target - cal.actual(best), -kMaxResidue, kMaxResidue);
  return best;
}

// A reversal not under way yet is made only for at least kMinReversalTravel of planned
// travel in the new direction (the inner wheel of a short move on an Rmin arc is planned a
// fraction of a mm; that of a long Rmin link several mm).
bool WheelCommandLayer::worth_reversing(int wheel, double planned_travel) const {
  const WheelReversal& r = reversal_[wheel];
  const int want = sign(planned_travel);
  if (want == 0 || r.committed() == 0 || r.committed() == want || r.pending() == want) return true;
  return std::abs(planned_travel) >= kMinReversalTravel;
}

void WheelCommandLayer::sent(int wheel, int command) {
  reversal_[wheel].sent(calibration(wheel).actual(command), settings_.step);
}

WheelCommand WheelCommandLayer::command(WheelSpeeds wanted, WheelSpeeds ff, WheelSpeeds ahead) {
  prearmed_ = {0, 0};
  WheelCommand c;
  c.left = round_wheel(0, wanted.left, ff.left, ahead.left);
  c.right = round_wheel(1, wanted.right, ff.right, ahead.right);
  // A wheel serving its reversal pause does not move, whatever it is sent.
  const auto expected = [&](int wheel, int cmd) {
    return reversal_[wheel].committed() == sign(cmd) || reversal_[wheel].committed() == 0 ? calibration(wheel).actual(cmd) : 0.0;
  };
  c.expected = {expected(0, c.left), expected(1, c.right)};
  sent(0, c.left);
  sent(1, c.right);
  return c;
}

// The early command of a wheel during a stop. Cases, by what the motor is doing:
//   - no reversal needed (it already turns the new way, or has never moved): zero;
//   - a reversal toward the new direction half served (from earlier in this stop, or cut
//     short in the last move): hold the command that serves it, or start the slowest one
//     when the time left is the pause left;
//   - a fresh reversal: prearm_fresh picks the speed whose pause ends with the stop.
int WheelCommandLayer::prearm_wheel(int wheel, double time_left, double next) {
  const int want = sign(next);
  const WheelReversal& r = reversal_[wheel];
  if (!settings_.prearm_reversals || want == 0 || r.committed() == 0 || r.committed() == want) {
    prearmed_[wheel] = 0;
    return 0;
  }
  if (r.pending() != want) return worth_reversing(wheel, next) ? prearm_fresh(wheel, time_left, want) : 0;
  if (prearmed_[wheel] != 0) return prearmed_[wheel];  // keep the pause's clock running
  if (time_left - settings_.command_latency > r.pause_left()) return 0;
  prearmed_[wheel] = smallest_command(calibration(wheel), want);
  return prearmed_[wheel];
}

int WheelCommandLayer::prearm_fresh(int wheel, double time_left, int want) {
  // The pause the motor will take, as a function of the speed that starts it, should end
  // as the stop does: pick that speed, or wait until one exists.
  const double pause = time_left - settings_.command_latency;
  double speed = 0.0;
  const WheelCalibration cal = calibration(wheel);
  const double slowest = std::abs(cal.actual(smallest_command(cal, want)));
  if (pause > dwell_.slow) return 0;  // too early for any pause the law gives
  if (pause > dwell_.slow - settings_.step && slowest < dwell_.slow_below) {
    speed = slowest;  // the slow branch, started within a period of on time
  } else if (pause <= dwell_.at(dwell_.slow_below + kBranchMargin)) {
    // The linear branch: the speed whose pause is the time left (or the fastest allowed).
    speed = dwell_.slope < 0 ? (dwell_.intercept - std::max(0.0, pause)) / -dwell_.slope : settings_.prearm_max_speed;
    speed = std::clamp(speed, dwell_.slow_below + kBranchMargin, std::max(settings_.prearm_max_speed, dwell_.slow_below + kBranchMargin));
  } else {
    return 0;  // between the branches: wait for the linear one
  }
  if (!(dwell_.at(speed) > 0)) return 0;  // no pause to take up
  const int cmd = static_cast<int>(std::lround((want * speed - cal.offset) / cal.gain));
  if (cal.actual(cmd) == 0.0 || sign(cmd) != want) return 0;
  prearmed_[wheel] = cmd;
  return cmd;
}

WheelCommand WheelCommandLayer::hold(double time_left, WheelSpeeds next) {
  residue_ = {0.0, 0.0};
  WheelCommand c;
  c.left = prearm_wheel(0, time_left, next.left);
  c.right = prearm_wheel(1, time_left, next.right);
  // A pre-armed wheel waits out its pause: it is not expected to move.
  c.expected = {};
  sent(0, c.left);
  sent(1, c.right);
  return c;
}

void WheelCommandLayer::observe(double left_command, double left_measured, double right_command,
                                double right_measured) {
  if (!settings_.calibration.adapt) return;
  estimators_[0].update(left_command, left_measured);
  estimators_[1].update(right_command, right_measured);
}

void WheelCommandLayer::reset_rounding() { residue_ = {0.0, 0.0}; }

}  // namespace kerf::executor
