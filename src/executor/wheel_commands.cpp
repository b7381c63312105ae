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
constexpr double kOutlier = 8.0;  // mm/s
// Gains outside this range are not a motor any more: keep the estimate inside it.
constexpr double kMinGain = 0.3, kMaxGain = 3.0;

int sign(double v) { return (v > 0) - (v < 0); }

}  // namespace

double WheelCalibration::actual(int command) const {
  if (command == 0 || std::abs(command) < dead_band) return 0.0;
  return gain * command + offset;
}

WheelEstimator::WheelEstimator(const WheelCalibration& prior)
    : cal_(prior), prior_(prior),
      p_{kPriorGainSigma * kPriorGainSigma, 0.0, 0.0, kPriorOffsetSigma * kPriorOffsetSigma} {}

void WheelEstimator::update(double command, double measured) {
  const double predicted = cal_.gain * command + cal_.offset;
  const double error = measured - predicted;
  if (std::abs(error) > kOutlier) return;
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
                                  settings.calibration.dead_band})} {}

WheelCalibration WheelCommandLayer::calibration(int wheel) const { return estimators_[wheel].calibration(); }

int WheelCommandLayer::round_wheel(int wheel, double wanted, double ff) {
  const WheelCalibration cal = calibration(wheel);
  const int allowed = sign(ff);
  const double target = wanted + residue_[wheel];
  if (allowed == 0 || sign(target) != allowed) {
    residue_[wheel] = 0.0;  // what cannot be delivered without a reversal is not owed
    return 0;
  }
  // Candidates: stand still, the smallest moving command, the two integers around the
  // inverse of the calibration (all in the allowed direction).
  const int smallest = allowed * std::max(1, static_cast<int>(std::ceil(cal.dead_band)));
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
  if (best != 0) direction_[wheel] = allowed;
  return best;
}

WheelCommand WheelCommandLayer::command(WheelSpeeds wanted, WheelSpeeds ff) {
  prearmed_ = {0, 0};
  WheelCommand c;
  c.left = round_wheel(0, wanted.left, ff.left);
  c.right = round_wheel(1, wanted.right, ff.right);
  c.expected = {calibration(0).actual(c.left), calibration(1).actual(c.right)};
  return c;
}

int WheelCommandLayer::prearm_wheel(int wheel, double time_left, double next) {
  const int want = sign(next);
  if (!settings_.prearm_reversals || want == 0) return 0;
  if (prearmed_[wheel] != 0) return prearmed_[wheel];  // keep the pause's clock running
  if (direction_[wheel] == 0 || want == direction_[wheel]) return 0;
  // The pause the motor will take, as a function of the speed that starts it, should end
  // as the stop does: pick that speed, or wait until one exists.
  const double pause = time_left - settings_.command_latency;
  double speed = 0.0;
  const WheelCalibration cal = calibration(wheel);
  const double slowest = cal.actual(want * std::max(1, static_cast<int>(std::ceil(cal.dead_band))));
  if (pause > dwell_.slow) return 0;  // too early for any pause the law gives
  if (pause > dwell_.slow - settings_.step && std::abs(slowest) < dwell_.slow_below) {
    speed = std::abs(slowest);  // the slow branch, started within a period of on time
  } else if (pause <= dwell_.at(dwell_.slow_below)) {
    // The linear branch: the speed whose pause is the time left (or the fastest allowed).
    speed = dwell_.slope < 0 ? (dwell_.intercept - std::max(0.0, pause)) / -dwell_.slope : settings_.prearm_max_speed;
    speed = std::clamp(speed, dwell_.slow_below, settings_.prearm_max_speed);
  } else {
    return 0;  // between the branches: wait for the linear one
  }
  if (!(dwell_.at(speed) > 0)) return 0;  // no pause to take up
  const int cmd = static_cast<int>(std::lround((want * speed - cal.offset) / cal.gain));
  if (cal.actual(cmd) == 0.0 || sign(cmd) != want) return 0;
  prearmed_[wheel] = cmd;
  direction_[wheel] = want;
  return cmd;
}

WheelCommand WheelCommandLayer::hold(double time_left, WheelSpeeds next) {
  residue_ = {0.0, 0.0};
  WheelCommand c;
  c.left = prearm_wheel(0, time_left, next.left);
  c.right = prearm_wheel(1, time_left, next.right);
  // A pre-armed wheel waits out its pause: it is not expected to move.
  c.expected = {};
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
