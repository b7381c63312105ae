// kerf-run's settings as typed values: the executor tables of the robot profile ([link],
// [pose], [control], [control.calibration]; docs/profiles.md) and the command line.
// Plain data: reading them is run_profile.cpp's job, using them the loop's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "executor/mpc/mpc.hpp"
#include "formats/profile.hpp"

namespace kerf::executor {

enum class OiMode { Safe, Full };

// The serial link to the Open Interface.
struct LinkSettings {
  int baud = 57600;             // the first Create's Open Interface rate
  OiMode mode = OiMode::Safe;   // Safe keeps the robot's own cliff and wheel-drop stops armed
  bool sensors = true;          // stream packets 7 and 14 and stop on bumps, drops, stalls
  double silent_after = 0.2;    // s without a valid stream frame (13 frames of 15 ms): the link
                                // is frozen; a busy computer's 0.1 s hiccup is not
  double write_timeout = 0.1;   // s a write may wait for room before it is an error
  double startup_grace = 1.0;   // s after asking for the stream before silence counts
};

// The pose feed (UDP on loopback).
struct PoseSettings {
  int port = 5600;
  double stale_after = 0.2;  // s since the last good pose arrived
  double jump_mm = 10.0;     // between consecutive poses; ~0.3 mm is normal at the feed rate
  double jump_rad = 0.2;     // heading change between consecutive poses
  double min_quality = 0.5;  // poses below it are ignored
  double latency = 0.02;     // s between the pose's instant and its arrival (mocap estimate)
};

// The wheel calibration: actual = gain * command + offset (mm/s) per wheel.
struct WheelCalibrationSettings {
  double left_gain = 0.855;     // the authors' measurement of their robot
  double right_gain = 0.7337;
  double left_offset = -1.889;  // mm/s
  double right_offset = -0.611;
  double dead_band = 5.0;       // mm/s of command below which a wheel does not turn
  bool adapt = true;            // refine online from the measured motion
};

// The controller and the reference clock.
struct ControlSettings {
  int horizon = MpcConfig{}.horizon;  // MPC steps (the MPC's default, 20)
  double step = MpcConfig{}.step;     // s per step = the control period (0.05)
  MpcWeights weights;               // the MPC's own defaults (docs/controller.md)
  int max_iterations = MpcConfig{}.max_iterations;  // Ipopt iterations per solve
  double abort_cross_track = 15.0;  // mm: beyond it the run stops
  double command_latency = 0.06;    // s from sending a command to the wheels following it:
                                    // a serial hop (~0.01) and the motors' lag (~0.05), estimated
  double watchdog_after = 0.2;      // s without a fresh command before the watchdog sends zero
  double lag_full_rate = 2.0;       // mm of along-track lag below which the plan runs at rate 1
  double lag_zero_rate = 10.0;      // mm of lag at which the plan clock stops
  double settle_speed = 2.0;        // mm/s: a robot slower than this has settled
  double settle_timeout = 1.0;      // s a planned stop may be prolonged waiting for that
  bool prearm_reversals = true;     // start a wheel's reversal pause during the planned stop
  double prearm_max_speed = 30.0;   // mm/s: the fastest early command (if the pause is absent)
  double resume_distance = 5.0;     // mm: --resume refuses a robot farther than this
  double resume_heading = 0.1;      // rad: ... or turned more than this
  WheelCalibrationSettings calibration;
};

// A robot profile as kerf-run reads it: the planner's [robot] plus the executor's tables.
struct RunProfile {
  formats::RobotProfile robot;
  LinkSettings link;
  PoseSettings pose;
  ControlSettings control;
  std::string source = "built-in";  // the file it came from
};

// The command line.
struct RunOptions {
  std::string plan;
  std::string log;
  std::optional<std::string> robot;
  std::optional<std::string> port;
  std::optional<int> pose_port;
  std::optional<std::string> resume;
  bool json = false;
  double time_scale = 1.0;
  bool sim = false;
  std::optional<std::string> sim_profile;
  std::vector<std::string> sim_faults;
  std::vector<std::string> sim_args;  // passed to kerf-sim as they are
  double sim_start[3] = {0.0, 0.0, 0.0};  // mm, mm, rad offset from the plan's first pose
};

}  // namespace kerf::executor
