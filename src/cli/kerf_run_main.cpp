// kerf-run: streams a saved trajectory to an Open Interface robot under MPC (docs/executor.md).
// Thin: parsing the command line and catching signals; the rest is kerf_executor.
#include <signal.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <sstream>

#include "cli/exit_status.hpp"
#include "executor/run_program.hpp"

namespace {

// A signal handler can reach nothing but a static: the one flag the loop polls.
std::atomic<int> g_signal{0};

extern "C" void on_signal(int signo) { g_signal.store(signo); }

void install_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocked call returns and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);  // a closed link is an error to report, not a death
}

bool parse_triple(const std::string& text, double out[3]) {
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  in >> out[0] >> c1 >> out[1] >> c2 >> out[2];
  return in && c1 == ',' && c2 == ',' && in.peek() == EOF;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kerf-run: run a saved trajectory on an Open Interface robot (iRobot Create) under MPC", "kerf-run"};
  app.set_version_flag("--version", std::string("kerf-run ") + KERF_VERSION);
  kerf::executor::RunOptions o;
  std::string start;
  app.add_option("plan", o.plan, "the trajectory, PLAN.traj.csv")->required();
  app.add_option("--log", o.log, "the run log to write, RUN.log.csv (with --resume: that log)");
  app.add_option("--robot", o.robot, "robot profile (TOML): [robot], [link], [pose], [control]");
  auto* port = app.add_option("--port", o.port, "serial device of the robot");
  auto* sim = app.add_flag("--sim", o.sim, "start kerf-sim and run against it");
  port->excludes(sim);
  app.add_option("--pose-port", o.pose_port, "UDP port of the pose feed (default: the profile's, 5600; with --sim a free one)")
      ->check(CLI::Range(1, 65535));
  app.add_option("--resume", o.resume, "continue the run logged in RUN.log.csv from its last progress");
  app.add_flag("--json", o.json, "print the final figures as JSON on stdout");
  app.add_option("--time-scale", o.time_scale, "run the clock K times faster (simulation)")->check(CLI::PositiveNumber);
  app.add_option("--sim-profile", o.sim_profile, "kerf-sim's profile (TOML)")->needs(sim);
  app.add_option("--sim-fault", o.sim_faults, "a kerf-sim fault, e.g. pose-stop@5 (repeatable)")->needs(sim);
  app.add_option("--sim-start", start, "DX,DY,DTHETA: start the simulated robot off the plan's first pose (mm, mm, rad)")->needs(sim);
  app.add_option("--sim-arg", o.sim_args, "one more argument for kerf-sim, as it is (repeatable)")->needs(sim)->allow_extra_args(false);
  try {
    app.parse(argc, argv);
    if (!o.sim && !o.port) throw CLI::ValidationError("--port", "give --port DEV or --sim");
    if (o.resume && o.log.empty()) o.log = *o.resume;
    if (o.log.empty()) throw CLI::ValidationError("--log", "give --log RUN.log.csv");
    if (o.resume && *o.resume != o.log) throw CLI::ValidationError("--resume", "appends to its own log: give the same file to --log, or no --log");
    if (!start.empty() && !parse_triple(start, o.sim_start)) throw CLI::ValidationError("--sim-start", "expected DX,DY,DTHETA");
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return code(rc == 0 ? kerf::cli::ExitStatus::Ok : kerf::cli::ExitStatus::Usage);
  }
  install_handlers();
  return kerf::executor::run_program(o, g_signal);
}
