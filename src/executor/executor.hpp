// The control loop of kerf-run: each period it checks for faults (signal, watchdog, link,
// sensors, pose), estimates where the robot is and will be, advances the reference clock,
// solves for the wheel speeds, maps them onto commands, sends them and logs the period; on
// every way out it stops the robot first.
//
// How to use it:
//   1. Open the link, the pose feed and the log; build a Reference and a Controller.
//   2. Executor ex(parts, t_offset); RunSummary s = ex.run(start_progress, resumed);
//   3. s.status is Done for a whole program, else the stop that ended it.
// The loop reads time only from parts.clock. It does not parse files or command lines,
// and does not start kerf-sim (run_program.cpp and sim_child.hpp do).
#pragma once

#include <array>
#include <stdexcept>
#include <atomic>
#include <string>
#include <vector>

#include "executor/clock.hpp"
#include "executor/controller.hpp"
#include "executor/pose_feed.hpp"
#include "executor/reference.hpp"
#include "executor/robot_link.hpp"
#include "executor/run_log.hpp"
#include "executor/run_options.hpp"
#include "executor/status_line.hpp"

namespace kerf::executor {

struct ExecutorParts {
  Clock& clock;
  RobotLink& link;
  PoseFeed& poses;
  RunLog& log;
  Controller& controller;
  const Reference& reference;
  const RunProfile& profile;
  StatusLine& status_line;
  const std::atomic<int>& signal;  // non-zero once SIGINT or SIGTERM arrived
};

// --resume found the robot too far from where the earlier run stopped.
class ResumeRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunSummary {
  RunStatus status = RunStatus::Done;
  std::string reason;          // the stop's message
  double duration = 0.0;       // s of run time
  double progress = 0.0;       // plan s reached
  double peak_cross_track = 0.0, rms_cross_track = 0.0;  // mm, measured poses
  double solve_p50_ms = 0.0, solve_p99_ms = 0.0;
  std::array<int, kRunStatusCount> counts{};  // rows per status
};

class Executor {
 public:
  // t_offset: run time already logged (a resumed run goes on from there).
  Executor(ExecutorParts parts, double t_offset = 0.0);
  // Starts the link, waits for a first pose, runs to the end or a stop. Never throws for a
  // fault of the robot, the link or the feed: those are stops. With `resumed`, the robot
  // must stand near the plan's pose at start_progress, else ResumeRefused (robot stopped).
  RunSummary run(double start_progress, bool resumed = false);

 private:
  ExecutorParts parts_;
  double t_offset_;
};

// The summary as one JSON object (for --json).
std::string summary_json(const RunSummary& s);

}  // namespace kerf::executor
