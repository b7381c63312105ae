#include "executor/executor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "executor/motion_estimate.hpp"
#include "executor/watchdog.hpp"
#include "executor/progress_clock.hpp"
#include "executor/wheel_commands.hpp"
#include "executor/wheel_observer.hpp"

namespace kerf::executor {

namespace {

// Poses averaged into one measurement: 0.1 s is 10 poses at 100 Hz (noise down by ~3) and
// a lag of 0.05 s that the prediction from the mean's instant takes out.
constexpr double kMeanWindow = 0.1;  // s
// Poses fitted for the robot's speed (settling) and the wheel estimator.
constexpr double kFitWindow = 0.5;  // s
// Plan time either side of the reference searched for the nearest point of the path: at the
// feed that is ~50 mm, far more than any tracking error short of an abort.
constexpr double kCrossTrackWindow = 2.0;  // s
// How long to wait for the first pose before giving up.
constexpr double kFirstPoseWait = 2.0;  // s
// After the stop the link stays open this long, for the zero to be taken (a robot whose link
// froze for less than this gets it when it thaws) before the other end sees it close.
constexpr double kStopLinger = 0.5;  // s
// A receiver thread that has not looked for this long is broken or starved beyond any use:
// its silence is then judged from now, whatever it last saw.
constexpr double kWatcherGone = 1.0;  // s
// A period that overran is counted as at most this many periods of plan time.
constexpr double kMaxPeriods = 2.0;
// How far ahead each wheel's planned travel is added up, to decide whether a reversal is
// worth its pause (wheel_commands.hpp, kMinReversalTravel): the inner wheel of an Rmin arc
// is planned 0.4 mm/s, so a 10 s look-ahead sees an Rmin link's 4 mm.
constexpr double kTravelLookAhead = 10.0;  // s

// Each wheel's planned travel (mm, signed) from plan time t until the plan stops it or turns
// it back, up to kTravelLookAhead s. A stop at t itself is skipped (for a stop's next move).
WheelSpeeds travel_ahead(const Reference& reference, double t, double step) {
  const int n = std::max(1, static_cast<int>(std::lround(kTravelLookAhead / step)));
  std::array<double, 2> travel{0.0, 0.0};
  std::array<bool, 2> open{true, true};
  bool moved = false;
  for (const ReferenceStep& r : reference.horizon(std::min(t, reference.end_time()), step, n)) {
    if (r.motion == Motion::Stopped) {
      if (moved) break;
      continue;
    }
    moved = true;
    const std::array<double, 2> ff{r.ff.left, r.ff.right};
    for (int w = 0; w < 2; ++w) {
      if (!open[w]) continue;
      if (travel[w] != 0.0 && ff[w] * travel[w] < 0.0) open[w] = false;  // turned back
      else travel[w] += ff[w] * step;
    }
  }
  return {travel[0], travel[1]};
}

struct Fault {
  RunStatus status;
  std::string message;
};

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t i = static_cast<size_t>(std::round(q * static_cast<double>(v.size() - 1)));
  return v[i];
}

// The loop's state for one run.
class Loop {
 public:
  Loop(ExecutorParts& parts, double t_offset)
      : p_(parts), s_(parts.profile), t_offset_(t_offset),
        layer_(s_.control, s_.robot.reversal_dwell),
        observer_({kFitWindow, s_.control.command_latency + s_.pose.latency, s_.robot.reversal_dwell.slow + 0.5,
                   s_.control.calibration.dead_band, s_.robot.wheel_base}) {}

  RunSummary run(double start_progress, bool resumed);

 private:
  std::optional<Fault> check_faults(double now);
  std::optional<Fault> wait_first_pose();
  void check_resume(double progress) const;
  void period(double now, double dt);
  void stop(const Fault& fault);
  void log_row(RunRow row);
  double run_time(double now) const { return now - t0_ + t_offset_; }

  ExecutorParts& p_;
  const RunProfile& s_;
  double t_offset_;
  double t0_ = 0.0;
  WheelCommandLayer layer_;
  WheelObserver observer_;
  CommandHistory history_;
  std::optional<ProgressClock> progress_;
  std::optional<Watchdog> watchdog_;
  double theta_offset_ = 0.0;  // 2 pi k: the feed's heading branch onto the plan's
  bool holding_ = false;
  std::optional<Fault> stop_;
  RunRow last_{};
  RunSummary summary_;
  std::vector<double> solve_ms_;
  double sum_xt2_ = 0.0;
};

std::optional<Fault> Loop::check_faults(double now) {
  if (p_.signal.load() != 0) return Fault{RunStatus::Signal, "signal " + std::to_string(p_.signal.load()) + " received"};
  if (watchdog_ && watchdog_->fired())
    return Fault{RunStatus::Watchdog, fmt("the control loop sent no command for %.2f s; the watchdog sent zero", s_.control.watchdog_after)};
  const SensorReport sensors = p_.link.sensors();
  if (!sensors.read_error.empty()) return Fault{RunStatus::SerialError, sensors.read_error};
  if (sensors.latched.bump()) return Fault{RunStatus::Bump, std::string("bumper pressed (") + (sensors.latched.bump_left ? "left" : "right") + ")"};
  if (sensors.latched.wheel_drop()) return Fault{RunStatus::WheelDrop, "a wheel or the caster dropped"};
  if (sensors.latched.overcurrent())
    return Fault{RunStatus::Overcurrent, std::string("overcurrent on the ") + (sensors.latched.overcurrent_left ? "left" : "right") + " wheel (stalled?)"};
  if (s_.link.sensors) {
    // Judged at the reader's last look, not now: a reader the machine starved has not seen
    // the frames that are waiting for it, and that is not the robot's silence.
    double seen = std::max(sensors.last_look, p_.link.stream_started());
    if (now - seen > kWatcherGone) seen = now;
    const double since = sensors.last_frame >= 0 ? seen - sensors.last_frame : seen - p_.link.stream_started();
    const double limit = sensors.last_frame >= 0 ? s_.link.silent_after : s_.link.startup_grace;
    if (since > limit) return Fault{RunStatus::SerialSilent, fmt("no valid sensor frame for %.2f s (limit %.2f s): the link or the robot is frozen", since, limit)};
  }
  return std::nullopt;
}

std::optional<Fault> Loop::wait_first_pose() {
  // Poll often: the robot is standing and nothing else waits.
  constexpr double kPollEvery = 0.01;  // s
  const double until = p_.clock.now() + kFirstPoseWait;
  while (p_.clock.now() < until) {
    if (p_.signal.load() != 0) return Fault{RunStatus::Signal, "signal received before the first pose"};
    const PoseSnapshot snap = p_.poses.snapshot(0.0);
    if (snap.latest) {
      const double ref = p_.reference.at(progress_->progress()).pose.theta;
      constexpr double kTwoPi = 2.0 * std::numbers::pi;
      theta_offset_ = kTwoPi * std::round((ref - snap.latest->theta) / kTwoPi);
      return std::nullopt;
    }
    p_.clock.sleep_until(p_.clock.now() + kPollEvery);
  }
  return Fault{RunStatus::PoseStale, fmt("no pose arrived on UDP port %.0f within %.1f s", p_.poses.port(), kFirstPoseWait)};
}

void Loop::check_resume(double progress) const {
  const PoseSnapshot snap = p_.poses.snapshot(kMeanWindow);
  const std::optional<TimedPose> m = mean_pose(snap.recent, 0.0);
  const Pose2 ref = p_.reference.at(progress).pose;
  const Pose2 at = m ? m->pose : Pose2{snap.latest->x, snap.latest->y, snap.latest->theta};
  const double d = std::hypot(at.x - ref.x, at.y - ref.y);
  const double turn = std::abs(at.theta + theta_offset_ - ref.theta);
  if (d > s_.control.resume_distance || turn > s_.control.resume_heading)
    throw ResumeRefused(fmt("the robot is %.1f mm and %.3f rad from the plan's pose where the earlier run stopped", d, turn) +
                        fmt(" (limits %.1f mm, %.2f rad): put it back there first", s_.control.resume_distance, s_.control.resume_heading));
}

RunSummary Loop::run(double start_progress, bool resumed) {
  t0_ = p_.clock.now();
  progress_.emplace(p_.reference, s_.control, start_progress);
  try {
    p_.link.start();
  } catch (const SerialError& e) {
    stop({RunStatus::SerialError, e.what()});
    return summary_;
  }
  if (auto f = wait_first_pose()) {
    stop(*f);
    return summary_;
  }
  if (resumed) {
    try {
      check_resume(progress_->progress());
    } catch (const ResumeRefused&) {
      p_.link.stop();
      p_.link.finish(kStopLinger);
      throw;
    }
  }
  watchdog_.emplace(p_.clock, s_.control.watchdog_after, [this] { p_.link.send_zero(); });
  watchdog_->start();
  const double step = s_.control.step;
  double next = p_.clock.now();
  double last = next - step;
  while (!stop_) {
    const double now = p_.clock.now();
    const double dt = std::min(now - last, kMaxPeriods * step);
    last = now;
    period(now, dt);
    if (stop_) break;
    next += step;
    if (next < p_.clock.now()) next = p_.clock.now();  // overran: do not try to catch up
    p_.clock.sleep_until(next);
  }
  return summary_;
}

void Loop::log_row(RunRow row) {
  p_.log.row(row);
  last_ = row;
  ++summary_.counts[static_cast<size_t>(row.status)];
  if (std::isfinite(row.cross_track) && std::isfinite(row.x)) {
    summary_.peak_cross_track = std::max(summary_.peak_cross_track, std::abs(row.cross_track));
    sum_xt2_ += row.cross_track * row.cross_track;
  }
  if (row.solve_ms > 0) solve_ms_.push_back(row.solve_ms);
  p_.status_line.update({row.progress, p_.reference.end_time(), row.section, row.kind, row.cross_track,
                         summary_.peak_cross_track, std::string(formats::status_name(row.status)).c_str()});
}

void Loop::stop(const Fault& fault) {
  const double now = p_.clock.now();
  stop_ = fault;
  const bool zero_ok = p_.link.stop();  // first: nothing may delay the zero
  if (watchdog_) watchdog_->stop();
  RunRow row = last_;
  if (summary_.counts == std::array<int, kRunStatusCount>{}) {
    const double prog = progress_ ? progress_->progress() : 0.0;
    const ReferenceSample ref = p_.reference.at(prog);
    row.x_ref = ref.pose.x, row.y_ref = ref.pose.y, row.theta_ref = ref.pose.theta;
    row.x = row.y = row.theta = row.cross_track = NAN;
    row.progress = prog, row.section = ref.section, row.kind = ref.kind;
  }
  row.t = run_time(now);
  row.status = fault.status;
  row.ul = row.ur = 0.0;
  row.solve_ms = 0.0;
  log_row(row);
  p_.log.stopped(fault.status, fault.message + (zero_ok ? "" : "; the zero command could not be written"));
  p_.status_line.finish();
  p_.link.finish(kStopLinger);
  summary_.status = fault.status;
  summary_.reason = fault.message;
  summary_.duration = row.t;
  summary_.progress = row.progress;
  int rows = 0;
  for (int c : summary_.counts) rows += c;
  summary_.rms_cross_track = rows > 0 ? std::sqrt(sum_xt2_ / rows) : 0.0;
  summary_.solve_p50_ms = percentile(solve_ms_, 0.5);
  summary_.solve_p99_ms = percentile(solve_ms_, 0.99);
}

void Loop::period(double now, double dt) {
  if (auto f = check_faults(now)) return stop(*f);
  const PoseSnapshot snap = p_.poses.snapshot(kFitWindow);
  if (snap.jumped) return stop({RunStatus::PoseJump, snap.jump_message});
  // Age at the receiver's last look (see check_faults: the same reason).
  const double looked = now - snap.last_look > kWatcherGone ? now : snap.last_look;
  const double age = snap.latest ? std::max(looked, snap.latest->arrival) - snap.latest->arrival : INFINITY;
  if (age > s_.pose.stale_after) return stop({RunStatus::PoseStale, fmt("no pose for %.2f s (limit %.2f s)", age, s_.pose.stale_after)});
  std::vector<PoseSample> recent;
  for (const PoseSample& s : snap.recent)
    if (s.arrival >= now - kMeanWindow) recent.push_back(s);
  if (recent.empty()) recent.push_back(*snap.latest);
  TimedPose measured = *mean_pose(recent, s_.pose.latency);
  measured.pose.theta += theta_offset_;
  const double wb = s_.robot.wheel_base;
  const double t_effect = now + s_.control.command_latency;
  const Pose2 est_now = history_.predict(measured, now, wb);
  const Pose2 est_cmd = history_.predict(measured, t_effect, wb);
  const std::optional<MotionFit> fit = fit_motion(snap.recent);
  const ClockStatus cs = progress_->advance(dt, est_now, fit ? fit->speed() : 0.0);
  const double prog = progress_->progress();
  const ReferenceSample ref = p_.reference.at(prog);

  RunRow row;
  row.t = run_time(now);
  row.x_ref = ref.pose.x, row.y_ref = ref.pose.y, row.theta_ref = ref.pose.theta;
  row.x = measured.pose.x, row.y = measured.pose.y, row.theta = measured.pose.theta;
  row.progress = prog, row.section = ref.section, row.kind = ref.kind;
  row.cross_track = p_.reference.cross_track(measured.pose, prog, kCrossTrackWindow);
  if (std::abs(row.cross_track) > s_.control.abort_cross_track) {
    last_ = row;
    return stop({RunStatus::AbortCrossTrack, fmt("cross-track error %.1f mm passed the limit of %.1f mm", row.cross_track, s_.control.abort_cross_track)});
  }
  if (cs == ClockStatus::Done) {
    last_ = row;
    return stop({RunStatus::Done, "the whole program was run"});
  }
  row.status = cs == ClockStatus::Hold ? RunStatus::Hold : cs == ClockStatus::Waiting ? RunStatus::Waiting : RunStatus::Ok;

  WheelCommand cmd;
  const StopInterval* planned_stop = p_.reference.stop_at(prog);
  if (planned_stop && prog < p_.reference.end_time()) {
    cmd = layer_.hold(planned_stop->t1 - prog, travel_ahead(p_.reference, planned_stop->t1, s_.control.step));
    holding_ = true;
    row.status = RunStatus::Hold;
  } else {
    if (holding_) p_.controller.reset();
    holding_ = false;
    const std::vector<ReferenceStep> horizon =
        p_.reference.horizon(prog + s_.control.command_latency, s_.control.step, s_.control.horizon);
    const MpcResult result = p_.controller.solve(est_cmd, horizon);
    const WheelSpeeds ff = horizon.front().ff;
    const bool solved = result.status == MpcStatus::Solved && !result.u.empty();
    if (!solved) row.status = RunStatus::SolveFailed;
    const WheelSpeeds ahead = travel_ahead(p_.reference, prog + s_.control.command_latency, s_.control.step);
    cmd = layer_.command(solved ? result.u.front() : ff, ff, ahead);
    row.ul_ff = ff.left, row.ur_ff = ff.right;
    row.solve_ms = result.solve_ms;
  }
  try {
    p_.link.drive(cmd.left, cmd.right);
  } catch (const SerialError& e) {
    last_ = row;
    return stop({RunStatus::SerialError, e.what()});
  }
  watchdog_->kick();
  history_.record(t_effect, cmd.expected);
  history_.prune(measured.t - kFitWindow);
  observer_.record(now, cmd.left, cmd.right, !holding_ && row.status != RunStatus::SolveFailed);
  if (const auto obs = observer_.observe(now, snap.recent))
    layer_.observe(obs->left_command, obs->left_measured, obs->right_command, obs->right_measured);
  row.ul = cmd.left, row.ur = cmd.right;
  log_row(row);
}

}  // namespace

Executor::Executor(ExecutorParts parts, double t_offset) : parts_(parts), t_offset_(t_offset) {}

RunSummary Executor::run(double start_progress, bool resumed) {
  Loop loop(parts_, t_offset_);
  return loop.run(start_progress, resumed);
}

std::string summary_json(const RunSummary& s) {
  std::string out = "{\"status\": \"" + std::string(formats::status_name(s.status)) + "\", \"reason\": \"";
  for (char c : s.reason) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "\", \"duration\": %.3f, \"progress\": %.3f, \"peak_cross_track\": %.3f, \"rms_cross_track\": %.3f, "
                "\"solve_p50_ms\": %.3f, \"solve_p99_ms\": %.3f, \"counts\": {",
                s.duration, s.progress, s.peak_cross_track, s.rms_cross_track, s.solve_p50_ms, s.solve_p99_ms);
  out += buf;
  for (size_t i = 0; i < kRunStatusCount; ++i) {
    out += (i ? ", \"" : "\"") + std::string(formats::status_name(static_cast<RunStatus>(i))) + "\": " + std::to_string(s.counts[i]);
  }
  return out + "}}";
}

}  // namespace kerf::executor
