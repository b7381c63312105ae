#include "executor/run_program.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "executor/clock.hpp"
#include "executor/controller.hpp"
#include "executor/executor.hpp"
#include "executor/pose_feed.hpp"
#include "executor/reference.hpp"
#include "executor/robot_link.hpp"
#include "executor/run_log.hpp"
#include "executor/run_profile.hpp"
#include "executor/serial_port.hpp"
#include "executor/sim_child.hpp"
#include "formats/atomic_file.hpp"
#include "formats/digest.hpp"
#include "formats/input_error.hpp"
#include "formats/trajectory.hpp"

namespace kerf::executor {

namespace {

// Wall seconds kerf-sim may take to print its serial line.
constexpr double kSimStartWall = 10.0;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

// The simulated robot starts at `start` (the plan's first pose, or where a resumed run
// stopped) moved by --sim-start.
std::vector<std::string> sim_arguments(const RunOptions& o, const Pose2& start, int pose_port) {
  std::vector<std::string> args{
      "--start", number(start.x + o.sim_start[0]) + "," + number(start.y + o.sim_start[1]) + "," + number(start.theta + o.sim_start[2]),
      "--pose-port", std::to_string(pose_port), "--truth", truth_path_for(o.log), "--time-scale", number(o.time_scale)};
  if (o.sim_profile) args.insert(args.end(), {"--profile", *o.sim_profile});
  for (const std::string& f : o.sim_faults) args.insert(args.end(), {"--fault", f});
  args.insert(args.end(), o.sim_args.begin(), o.sim_args.end());
  return args;
}

MpcConfig mpc_config(const RunProfile& p, const formats::Trajectory& plan) {
  MpcConfig c;
  c.horizon = p.control.horizon;
  c.step = p.control.step;
  c.wheel_base = p.robot.wheel_base;
  c.wheel_max = p.robot.wheel_max;
  c.rmin = plan.meta.rmin;
  c.weights = p.control.weights;
  c.max_iterations = p.control.max_iterations;
  return c;
}

// The profile lines are the settings the run uses: the pose port is the one bound (--pose-port,
// or with --sim a free one), not the profile's default.
void write_log_head(RunLog& log, const RunOptions& o, const std::string& sha, RunProfile profile, int pose_port,
                    const formats::Trajectory& plan, const std::optional<LoggedRun>& resumed) {
  profile.pose.port = pose_port;
  if (resumed) {
    log.comment("resumed at progress " + number(resumed->last_progress) + " s after " + number(resumed->last_t) + " s");
    return;
  }
  log.comment("kerf-run-log 1");
  log.comment("program " + o.plan + " sha256 " + sha);
  log.comment("kerf_version " KERF_VERSION);
  log.comment("time_scale " + number(o.time_scale));
  log.comment("plan.rmin " + number(plan.meta.rmin));
  for (const std::string& line : describe(profile)) log.comment(line);
  log.header();
}

// The log (and with --sim the truth log) must be writable before anything starts: a missing
// folder found only once the simulator or the robot is up gives a confusing message. Checked
// without opening the file, so a run that cannot start clobbers no earlier log.
void check_log_folder(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw formats::WriteError(path, "no such folder: " + folder.string());
  if (::access(folder.c_str(), W_OK) != 0) throw formats::WriteError(path, "the folder is not writable");
}

// Everything after the inputs are read: the sim, the link, the loop.
int drive(const RunOptions& o, const RunProfile& profile, formats::Trajectory plan, const std::string& sha,
          const std::optional<LoggedRun>& resumed, const std::atomic<int>& signal) {
  ScaledClock clock(o.time_scale);
  const int pose_port = o.pose_port ? *o.pose_port : (o.sim ? 0 : profile.pose.port);
  PoseFeed poses(pose_port, profile.pose, clock);
  const Reference reference(std::move(plan), profile.robot.wheel_base);
  const double start = resumed ? resumed->last_progress : reference.start_time();
  std::unique_ptr<SimChild> sim;
  std::string device = o.port.value_or("");
  if (o.sim) {
    sim = std::make_unique<SimChild>(find_sim_executable(), sim_arguments(o, reference.at(start).pose, poses.port()), kSimStartWall);
    device = sim->device();
  }
  SerialPort port(device, profile.link.baud);
  std::unique_ptr<Controller> mpc = make_mpc_controller(mpc_config(profile, reference.trajectory()));
  // The first solve sets the optimiser up and is many times slower than the rest: made
  // here, before the robot moves and before any deadline applies.
  mpc->solve(reference.at(start).pose, reference.horizon(start, profile.control.step, profile.control.horizon));
  mpc->reset();
  // A solve may take at most this share of a period before the feed-forward goes instead.
  constexpr double kSolveBudget = 0.6;
  DeadlineController controller(std::move(mpc), kSolveBudget * profile.control.step * clock.wall_per_second());
  RunLog log(o.log, resumed.has_value());
  write_log_head(log, o, sha, profile, poses.port(), reference.trajectory(), resumed);
  RobotLink link(port, profile.link, clock);
  StatusLine status(::isatty(STDERR_FILENO) == 1, clock.wall_per_second());
  poses.start();
  ExecutorParts parts{clock, link, poses, log, controller, reference, profile, status, signal};
  Executor executor(parts, resumed ? resumed->last_t : 0.0);
  RunSummary s;
  try {
    s = executor.run(start, resumed.has_value());
  } catch (const ResumeRefused& e) {
    log.comment(std::string("resume refused: ") + e.what());
    std::cerr << "kerf-run: cannot resume: " << e.what() << "\n";
    return 1;
  }
  poses.stop();
  if (o.json) std::cout << summary_json(s) << std::endl;
  char buf[200];
  std::snprintf(buf, sizeof buf, " after %.1f s (plan at %.1f of %.1f s); cross-track peak %.2f mm, RMS %.2f mm", s.duration,
                s.progress, reference.end_time(), s.peak_cross_track, s.rms_cross_track);
  std::cerr << "kerf-run: " << formats::status_name(s.status) << ": " << s.reason << buf << "\n";
  return s.status == RunStatus::Done ? 0 : 1;
}

}  // namespace

std::string truth_path_for(const std::string& log_path) {
  std::string base = log_path;
  if (ends_with(base, ".csv")) base.resize(base.size() - 4);
  if (ends_with(base, ".log")) base.resize(base.size() - 4);
  return base + ".truth.csv";
}

int run_program(const RunOptions& o, const std::atomic<int>& signal) {
  try {
    const RunProfile profile = o.robot ? read_run_profile(*o.robot) : default_run_profile();
    formats::Trajectory plan = formats::read_trajectory(o.plan);
    if (plan.rows.empty()) throw formats::InputError(o.plan, "", "the trajectory has no rows");
    const std::string sha = formats::sha256_of_file(o.plan);
    std::optional<LoggedRun> resumed;
    if (o.resume) {
      resumed = read_run_log(*o.resume);
      if (!resumed->program_sha256.empty() && resumed->program_sha256 != sha)
        throw formats::InputError(*o.resume, "", "was run from a different program (sha256 " + resumed->program_sha256 + ")");
      if (resumed->last_status == RunStatus::Done)
        throw formats::InputError(*o.resume, "", "that run finished: nothing to resume");
    }
    check_log_folder(o.log);
    return drive(o, profile, std::move(plan), sha, resumed, signal);
  } catch (const formats::InputError& e) {
    std::cerr << "kerf-run: " << e.what() << "\n";
  } catch (const formats::WriteError& e) {
    std::cerr << "kerf-run: cannot write " << e.file() << ": " << e.reason() << "\n";
  } catch (const SerialError& e) {
    std::cerr << "kerf-run: serial link: " << e.what() << "\n";
  } catch (const SimError& e) {
    std::cerr << "kerf-run: simulator: " << e.what() << "\n";
  } catch (const std::runtime_error& e) {
    std::cerr << "kerf-run: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace kerf::executor
