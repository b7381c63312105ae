// Nonlinear model-predictive control of the blade robot (paper section V.B), solved with Ipopt.
//
// The model is the differential drive of the paper's eq. 3: states (x, y, theta) of the blade
// point midway between the wheels, inputs the left and right wheel speeds, predicted with one
// RK4 step per control step (inputs held over the step). The cost is quadratic in the deviation
// from the reference poses and from the feed-forward wheel speeds. The constraints are the
// wheel bounds and the blade's: while cutting forward no turn tighter than Rmin and no backing
// up; on reverse steps no forward motion and no turn tighter than Rmin; on stopped steps both
// wheels at zero.
//
// How to use it:
//   1. Build one MpcController per run from an MpcConfig; it keeps the Ipopt application and
//      the last solution between solves (warm start from the shifted previous solution).
//   2. Each control period, give solve() the pose the robot will have when the command takes
//      effect and the next `horizon` reference steps.
//   3. Send result.u[0]. If result.status is Failed, send the feed-forward instead (the
//      controller does not do that for you: the caller logs it).
//   4. Call reset() whenever what was sent differs from the last result.u[0] for other
//      reasons (a hold, a wait), or solves were skipped: the warm start shifts the previous
//      solution by exactly one step, and the rate weight compares with its first command.
//
// What it does not do: it knows nothing about dead bands, wheel gain errors, latency or
// integer command resolution. Those belong to the caller (src/executor), which maps the
// wheel speeds this returns onto commands for the real motors.
#pragma once

#include <memory>
#include <span>
#include <vector>

namespace kerf::executor {

struct Pose2 {
  double x = 0.0;      // mm
  double y = 0.0;      // mm
  double theta = 0.0;  // rad, unwrapped
};

struct WheelSpeeds {
  double left = 0.0;   // mm/s
  double right = 0.0;  // mm/s
};

// What the blade may do during one control step.
enum class Motion {
  Forward,  // cutting or linking: v >= 0 and |kappa| <= 1/Rmin
  Reverse,  // retracing the kerf: v <= 0 and |kappa| <= 1/Rmin
  Stopped,  // a planned stop (dwell, steering at standstill): both wheels zero
};

// Step k of the horizon: the input u_k is held over [t + k*step, t + (k+1)*step] and the
// predicted state at its end is compared with `pose`.
struct ReferenceStep {
  Pose2 pose;        // the reference at the end of step k
  WheelSpeeds ff;    // the feed-forward wheel speeds for step k
  Motion motion = Motion::Forward;
};

// Per-step weights of the quadratic cost. The defaults were chosen in closed loop on the
// ideal model at 26.6 mm/s with 1 mm (and 0.005 rad) pose noise: from 5 mm off a line or a
// 120 mm circle the error is below 0.5 mm within about 3 s, and under the noise consecutive
// commands differ by about 2 mm/s rms (docs/controller.md has the sweep).
struct MpcWeights {
  double cross_track = 1.0;  // per mm^2 of deviation across the reference heading
  double along_track = 0.1;  // per mm^2 of deviation along it (cheap: the executor's
                             // reference clock waits for a robot that falls behind)
  double heading = 300.0;    // per rad^2
  double input = 3.0e-3;     // per (mm/s)^2 of deviation from the feed-forward, per wheel
  double rate = 0.1;         // per (mm/s)^2 of change from one step's command to the next,
                             // per wheel (the first against the last command returned):
                             // damps the response to pose noise
};

struct MpcConfig {
  int horizon = 20;           // steps N
  double step = 0.05;         // s per step
  double wheel_base = 258.0;  // mm
  double wheel_max = 500.0;   // mm/s, either wheel (enforced through a box inside it: the
                              // straight-ahead top speed loses up to 1 %, the tightest turns
                              // more when Rmin > wheel_base / 2; blade_coordinates.hpp)
  double rmin = 127.0;        // mm, the blade's minimum turning radius
  MpcWeights weights;
  int max_iterations = 3;     // Ipopt iterations per solve; the last (feasible) iterate is
                              // used after: warm-started solves mostly need 1 or 2, and
                              // capping at 3 bounds the solve time without changing the
                              // tracking (docs/controller.md)
};

enum class MpcStatus { Solved, Failed };

struct MpcResult {
  MpcStatus status = MpcStatus::Failed;
  std::vector<WheelSpeeds> u;  // horizon inputs; u[0] is the one to send
  int iterations = 0;
  double solve_ms = 0.0;       // wall time of the solve
};

class MpcController {
 public:
  explicit MpcController(const MpcConfig& config);
  ~MpcController();
  MpcController(const MpcController&) = delete;
  MpcController& operator=(const MpcController&) = delete;

  // `reference` has exactly config.horizon steps (throws std::invalid_argument otherwise).
  MpcResult solve(const Pose2& now, std::span<const ReferenceStep> reference);

  // Forget the previous solution (after a stop, or a jump in the reference).
  void reset();

  const MpcConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kerf::executor
