// kerf-run against kerf-sim, both real processes on loopback: a whole program, every fault
// switch, SIGTERM mid-run, --resume, and bad usage. Runs at a raised time scale; the checks
// are on what the logs and the serial capture say, in the simulator's own clock.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "tests/executor/run_process.hpp"
#include "tests/executor/truth_figures.hpp"
#include "tests/support/process.hpp"

namespace fs = std::filesystem;
using kerf::test::read_log_text;
using kerf::test::read_truth;
using kerf::test::run_process;

namespace {

const std::string kRun = KERF_RUN_EXE;
const std::string kSim = KERF_SIM_EXE;
// Planned by `kerf plan tests/data/run/circle_r40.svg --rmin 30`: 10 s, inner wheel backwards.
const std::string kPlan = KERF_SOURCE_DIR "/tests/data/run/circle_r40.traj.csv";
// Whole runs go at twice the wall clock; fault runs at the wall clock's own pace, so that a
// busy two-core machine cannot stretch a control period past the limits they check (an
// overrun of 0.2 s is a watchdog stop, and detection is judged to three periods).
constexpr double kTimeScale = 2.0;
constexpr double kFaultTimeScale = 1.0;
// The executor's defaults the checks rest on (docs/executor.md, "Stops").
constexpr double kPeriod = 0.05;      // s, control period
constexpr double kStaleAfter = 0.2;   // s, [pose] stale_after
constexpr double kSilentAfter = 0.2;  // s, [link] silent_after
// The truth log samples every 10 ms and the link adds ~10 ms: allow both on top of the
// three control periods the contract gives.
constexpr double kZeroWithin = 3 * kPeriod + 0.02;
// After the zero command the true wheels must be below 1 mm/s within the simulated motor's
// lag: kerf-sim's time constant, 0.05 s, takes a wheel from 160 mm/s to 1 mm/s in
// 0.05 ln 160 = 0.25 s; one truth sample (10 ms) and the link (10 ms) on top. (Once this was
// 0.5 s from the fault: a pose stop judged one period late, at 115 mm/s, missed it by 0.06 s.)
constexpr double kStillAfterZero = 0.3;
constexpr double kStillSpeed = 1.0;  // mm/s
// Fault time: the robot is up to speed along the plan by then.
constexpr double kFaultAt = 3.0;

// The machine the tests run on may be saturated by other work (parallel builds): a process
// that waits its turn for 0.1 s looks like a frozen link. kerf-run and the kerf-sim it starts
// run at a raised priority where the tests may set one (as root); else as they are.
const std::string kNice = ::geteuid() == 0 ? "nice -n -10 " : "";

const std::string kZeroDrive("\x91\x00\x00\x00\x00", 5);

struct Paths {
  std::string dir, log, truth, capture;
  // A passing test leaves nothing behind; a failing one keeps its logs to look at.
  ~Paths() {
    if (!::testing::Test::HasFailure() && !dir.empty()) fs::remove_all(dir);
  }
};

Paths paths(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("kerf_run_e2e_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return {dir.string(), (dir / "run.log.csv").string(), (dir / "run.truth.csv").string(), (dir / "bytes.bin").string()};
}

std::string command(const Paths& p, const std::string& extra, double time_scale = kTimeScale) {
  char k[32];
  std::snprintf(k, sizeof k, "%g", time_scale);
  return "KERF_SIM=" + kSim + " " + kNice + kRun + " " + kPlan + " --sim --log " + p.log + " --time-scale " + k +
         " --sim-arg=--serial-capture=" + p.capture + " --sim-arg=--seed=1 " + extra;
}

// First truth time at or after `from` when both commands are zero.
double first_zero_command(const std::vector<kerf::test::TruthRow>& truth, double from) {
  for (const auto& r : truth)
    if (r.t >= from && r.ul_cmd == 0 && r.ur_cmd == 0) return r.t;
  return INFINITY;
}

// Largest true wheel speed from `from` on.
double fastest_wheel_after(const std::vector<kerf::test::TruthRow>& truth, double from) {
  double m = 0;
  for (const auto& r : truth)
    if (r.t >= from) m = std::max({m, std::abs(r.ul), std::abs(r.ur)});
  return m;
}

bool moving_at(const std::vector<kerf::test::TruthRow>& truth, double t) {
  for (const auto& r : truth)
    if (r.t >= t) return std::abs(r.ul) > 5 && std::abs(r.ur) > 5;
  return false;
}

// One fault: the run stops with `status`, the robot receives zero within three periods of
// `detectable` (for a frozen link, after it thaws: nothing reaches a robot before that), and
// its wheels are still within kStillAfterZero of receiving it.
void expect_fault_stop(const std::string& name, const std::string& fault, const std::string& status, double detectable) {
  const Paths p = paths(name);
  const auto r = run_process(command(p, "--sim-fault " + fault, kFaultTimeScale));
  EXPECT_EQ(r.status, 1) << r.out;
  const auto log = read_log_text(p.log);
  ASSERT_FALSE(log.rows.empty()) << r.out;
  EXPECT_EQ(log.rows.back().status(), status) << r.out;
  EXPECT_TRUE(log.has_comment("# stopped " + status + ":")) << r.out;
  EXPECT_EQ(log.rows.back().ul(), 0.0);
  EXPECT_EQ(log.rows.back().ur(), 0.0);
  const auto truth = read_truth(p.truth);
  ASSERT_TRUE(moving_at(truth, kFaultAt - 0.1)) << "the robot was not under way when the fault came";
  const double zero = first_zero_command(truth, kFaultAt);
  EXPECT_LE(zero - detectable, kZeroWithin) << "zero commanded at " << zero << " s";
  EXPECT_LT(fastest_wheel_after(truth, zero + kStillAfterZero), kStillSpeed);
  const std::string bytes = kerf::test::read_bytes(p.capture);
  ASSERT_GE(bytes.size(), 5u);
  EXPECT_EQ(bytes.substr(bytes.size() - 5), kZeroDrive);
}

std::string at(const char* kind, const char* arg = "") {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s@%g%s", kind, kFaultAt, arg);
  return buf;
}

}  // namespace

TEST(RunEndToEnd, WholeProgramOnTheSimulator) {
  const Paths p = paths("whole");
  const auto r = run_process(command(p, "--json"));
  ASSERT_EQ(r.status, 0) << r.out;
  // stdout and stderr come interleaved: the JSON is the line that starts with '{'.
  const size_t brace = r.out.find("\n{");
  ASSERT_NE(brace, std::string::npos) << r.out;
  const auto json = nlohmann::json::parse(r.out.substr(brace + 1, r.out.find('\n', brace + 1) - brace - 1));
  EXPECT_EQ(json["status"], "done");
  EXPECT_GT(json["counts"]["ok"].get<int>(), 50);
  const auto log = read_log_text(p.log);
  ASSERT_FALSE(log.comments.empty());
  EXPECT_EQ(log.comments.front(), "# kerf-run-log 1");
  EXPECT_TRUE(log.has_comment("# program " + kPlan + " sha256 "));
  EXPECT_EQ(log.header, "t,x_ref,y_ref,theta_ref,x,y,theta,ul_ff,ur_ff,ul,ur,cross_track,solve_ms,status,progress,section,kind");
  ASSERT_GT(log.rows.size(), 50u);
  for (const auto& row : log.rows) ASSERT_EQ(row.fields.size(), 17u);
  EXPECT_EQ(log.rows.back().status(), "done");
  EXPECT_TRUE(log.has_comment("# stopped done:"));
  // The head gives the pose port the run bound (with --sim a free one), not the profile's 5600.
  const auto port_line = std::find_if(log.comments.begin(), log.comments.end(),
                                      [](const std::string& c) { return c.rfind("# pose.port ", 0) == 0; });
  ASSERT_NE(port_line, log.comments.end());
  const int port = std::stoi(port_line->substr(12));
  EXPECT_GT(port, 0);
  EXPECT_NE(port, 5600);
  // The robot ends stopped, on the plan.
  const auto truth = read_truth(p.truth);
  ASSERT_FALSE(truth.empty());
  EXPECT_LT(std::abs(truth.back().ul), kStillSpeed);
  EXPECT_LT(std::abs(truth.back().ur), kStillSpeed);
  const auto plan = kerf::formats::read_trajectory(kPlan);
  const auto f = kerf::test::truth_vs_plan(plan.rows, truth);
  // The abort limit is 15 mm; this run tracks to about 0.4 mm (docs/executor.md, Figures).
  // 3 mm keeps a loaded machine's margin and fails a calibration locked 20 % off (8 to 9 mm).
  EXPECT_LT(f.peak, 3.0) << "peak " << f.peak;
  const std::string bytes = kerf::test::read_bytes(p.capture);
  ASSERT_GE(bytes.size(), 5u);
  EXPECT_EQ(bytes.substr(bytes.size() - 5), kZeroDrive);
  EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 128u);  // Start
  EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 131u);  // Safe
}

TEST(RunFaults, PoseStop) { expect_fault_stop("pose_stop", at("pose-stop"), "pose_stale", kFaultAt + kStaleAfter); }

TEST(RunFaults, PoseJump) { expect_fault_stop("pose_jump", at("pose-jump"), "pose_jump", kFaultAt); }

TEST(RunFaults, WheelStall) { expect_fault_stop("wheel_stall", at("wheel-stall", ":right"), "overcurrent", kFaultAt); }

TEST(RunFaults, SerialFreeze) {
  // Noticed at T + 0.2 s; the zero waits in the link until the robot thaws at T + 0.3 s,
  // within three periods of the noticing, and the wheels are still kStillAfterZero after the
  // thaw. (A shorter freeze is too close to the 0.2 s limit to be noticed every time.)
  expect_fault_stop("serial_freeze", at("serial-freeze", ":0.3"), "serial_silent", kFaultAt + kSilentAfter);
}

TEST(RunFaults, Bump) { expect_fault_stop("bump", at("bump", ":left"), "bump", kFaultAt); }

TEST(RunFaults, WheelDrop) { expect_fault_stop("wheel_drop", at("wheel-drop"), "wheel_drop", kFaultAt); }

TEST(RunSignals, SigtermMidRunLeavesAZeroDriveLast) {
  const Paths p = paths("sigterm");
  char k[32];
  std::snprintf(k, sizeof k, "%g", kFaultTimeScale);
  ::setenv("KERF_SIM", kSim.c_str(), 1);
  std::vector<std::string> argv{kRun, kPlan, "--sim", "--log", p.log, "--time-scale", k, "--sim-arg=--serial-capture=" + p.capture};
  if (!kNice.empty()) argv.insert(argv.begin(), {"/usr/bin/nice", "-n", "-10"});
  kerf::test::Child run(argv, p.dir + "/out.txt");
  // Wait until the run is under way (rows logged), then stop it. No timing is asserted.
  constexpr size_t kRowsFirst = 40;
  for (int i = 0; i < 2000 && kerf::test::rows_so_far(p.log) < kRowsFirst; ++i) kerf::test::sleep_s(0.01);
  ASSERT_FALSE(read_log_text(p.log).has_comment("# stopped")) << "the run stopped before the signal";
  run.signal(SIGTERM);
  EXPECT_EQ(run.wait(), 1);
  const auto log = read_log_text(p.log);
  ASSERT_FALSE(log.rows.empty());
  EXPECT_EQ(log.rows.back().status(), "signal");
  EXPECT_TRUE(log.has_comment("# stopped signal:"));
  const std::string bytes = kerf::test::read_bytes(p.capture);
  ASSERT_GE(bytes.size(), 7u);
  EXPECT_EQ(bytes.substr(bytes.size() - 5), kZeroDrive);
  EXPECT_EQ(bytes.substr(bytes.size() - 7, 2), std::string("\x96\x00", 2));  // the stream paused first
  const auto truth = read_truth(p.truth);
  ASSERT_FALSE(truth.empty());
  // From the last non-zero command on, the wheels are still within the motor's lag.
  double last_moving_cmd = 0;
  for (const auto& r : truth)
    if (r.ul_cmd != 0 || r.ur_cmd != 0) last_moving_cmd = r.t;
  ASSERT_GT(last_moving_cmd, 0.0);
  EXPECT_LT(fastest_wheel_after(truth, last_moving_cmd + kStillAfterZero), kStillSpeed);
}

TEST(RunResume, ContinuesAnInterruptedRunFromItsLastProgress) {
  const Paths p = paths("resume");
  auto first = run_process(command(p, "--sim-fault " + at("pose-stop"), kFaultTimeScale));
  ASSERT_EQ(first.status, 1) << first.out;
  const auto before = read_log_text(p.log);
  ASSERT_EQ(before.rows.back().status(), "pose_stale");
  // The simulated robot starts where the plan was left: the resumed run goes to the end.
  const auto second = run_process(command(p, "--resume " + p.log, kFaultTimeScale));
  EXPECT_EQ(second.status, 0) << second.out;
  const auto after = read_log_text(p.log);
  EXPECT_TRUE(after.has_comment("# resumed at progress"));
  EXPECT_GT(after.rows.size(), before.rows.size());
  EXPECT_EQ(after.rows.back().status(), "done");
  EXPECT_GE(after.rows[before.rows.size()].t(), before.rows.back().t());  // run time goes on
}

TEST(RunResume, RefusesARobotAwayFromWhereTheRunStopped) {
  const Paths p = paths("resume_far");
  ASSERT_EQ(run_process(command(p, "--sim-fault " + at("pose-stop"), kFaultTimeScale)).status, 1);
  const auto r = run_process(command(p, "--resume " + p.log + " --sim-start 25,0,0"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("cannot resume"), std::string::npos) << r.out;
}

TEST(RunUsage, NeedsAPortOrTheSimulator) {
  const auto r = run_process(kRun + " " + kPlan + " --log /tmp/x.log.csv");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--port"), std::string::npos) << r.out;
}

TEST(RunUsage, BadPlanIsOneClearError) {
  const Paths p = paths("badplan");
  const std::string bad = p.dir + "/bad.traj.csv";
  std::ofstream(bad) << "# kerf-trajectory 1\nnot json\n";
  const auto r = run_process("KERF_SIM=" + kSim + " " + kRun + " " + bad + " --sim --log " + p.log);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("bad.traj.csv"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(p.log));
}

TEST(RunUsage, MissingRobotIsAnError) {
  const Paths p = paths("noport");
  const auto r = run_process(kRun + " " + kPlan + " --port " + p.dir + "/no-such-tty --log " + p.log);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("no-such-tty"), std::string::npos) << r.out;
}

TEST(RunUsage, LogInAMissingFolderIsRefusedBeforeTheSimulatorStarts) {
  const Paths p = paths("nofolder");
  const std::string log = p.dir + "/no-such-folder/run.log.csv";
  const auto r = run_process("KERF_SIM=" + kSim + " " + kRun + " " + kPlan + " --sim --log " + log);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("no such folder"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("kerf-sim"), std::string::npos) << "the simulator was started: " << r.out;
}
