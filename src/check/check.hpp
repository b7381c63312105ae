// kerf check: the independent verifier of a trajectory against its drawing (docs/design.md, Contracts).
// It uses only formats/ and geometry's value types (points, loops), never the planner, the
// timing code or geometry/offset (it finds the kerf line itself), so that a planner bug cannot
// hide itself. See docs/check.md for what each check does and why.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "formats/trajectory.hpp"
#include "geometry/outline.hpp"
#include "geometry/types.hpp"

namespace kerf::check {

// The six checks of docs/check.md, in its order.
enum class Check { Motion, Curvature, Reverse, Part, Coverage, Limits };
inline constexpr size_t kCheckCount = 6;

enum class ViolationKind {
  Heading,         // (1) moves other than along theta (forward) or theta + pi (reverse)
  Pivot,           // (1) theta changes while the blade does not move
  ThetaJump,       // (1) theta jumps by a multiple of 2 pi: not unwrapped
  Curvature,       // (2) a forward turn tighter than Rmin, from d(theta)/ds between rows
  KappaColumn,     // (2) |kappa| > 1/Rmin in the kappa column
  ReverseOffKerf,  // (3) a reverse sample away from every earlier forward kerf
  ReverseHeading,  // (3) on earlier kerf, but not with the heading it was cut with
  EntersPart,      // (4) the path (plus half the kerf) inside material
  Uncovered,       // (5) a stretch of the target curve farther than the tolerance from the path
  TimeOrder,       // (6) t decreases
  Speed,           // (6) |v| or the distance moved per time above feed
  Accel,           // (6) |dv/dt| above accel
  WheelSpeed,      // (6) |v (1 +- kappa wheel_base / 2)| above wheel_max
  DirSign,         // (6) dir disagrees with the sign of v, or v changes sign without a stop
  Label,           // (6) kind not in O C I S L, links without section -1, cut index going back
};
inline constexpr size_t kViolationKindCount = 15;

const char* name(Check c);          // "motion", "curvature", ...
const char* name(ViolationKind k);  // "heading", "pivot", ...
Check check_of(ViolationKind k);

// Every tolerance with the reason for its size. Lengths mm, angles rad.
struct Tolerances {
  // The file's resolution (x, y, v to 6 decimals, t to 6, theta to 9): differences this
  // small are rounding, not motion.
  double position_resolution = 1e-5;
  double angle_resolution = 1e-8;
  double time_resolution = 2e-6;
  double speed_resolution = 1e-5;
  // A chord this short (or shorter) means the blade did not move.
  double still_distance = 1e-4;

  // (1) Motion. Linear interpolation between rows stays within 0.05 mm of the path
  // (formats.md), so the chord between rows may leave the line of their mean heading by
  // that much sideways.
  double heading_lateral = 0.05;

  // (2) Curvature. 2 sin(dtheta/2) / chord is exact for an arc; 1 % covers float error and
  // rounding on short chords while catching any real turn tighter than Rmin by more.
  double curvature_relative = 0.01;

  // (3) Reverse. Reverse samples and the earlier forward kerf are both chords within 0.05 mm
  // of the true path, so they may be 2 x 0.05 apart. Heading difference at the nearest kerf
  // point: 0.1 mm along an Rmin = 10 mm arc changes the heading by 0.01 rad; 0.02 rad over a
  // 1.3 mm step is 0.026 mm sideways. Reverse moves are also checked between rows, at points
  // at most reverse_step apart.
  double reverse_distance = 0.1, reverse_heading = 0.02, reverse_step = 1.0;

  // (4) Part. Depth into material allowed for the path widened by half the kerf: the
  // drawing's chord tolerance (0.01) plus the interpolation bound (0.05), rounded up.
  double part_penetration = 0.1;

  // (5) Coverage (docs/check.md): L sampled at <= 0.5 mm, each sample within 0.25 mm of the
  // path. Samples of L this near a reported unreachable polyline are excluded: plan.json
  // samples those stretches at <= 1 mm, whose chords stay within half of that of L.
  double coverage_distance = 0.25, coverage_step = 0.5;
  double unreachable_distance = 0.5;

  // (6) Limits may be exceeded by these fractions: v is written to 1e-6 mm/s, and 0.5 %
  // is below anything a robot could feel while catching a planner that ignores a limit.
  double speed_relative = 0.005, accel_relative = 0.02, wheel_relative = 0.005;
};

struct CheckOptions {
  // Unset: taken from the trajectory's metadata.
  std::optional<double> rmin;        // mm
  std::optional<double> kerf;        // mm, full kerf width
  std::optional<double> feed;        // mm/s
  std::optional<double> accel;       // mm/s^2 (unset in both: not checked)
  std::optional<double> wheel_base;  // mm (wheel speeds need both of these)
  std::optional<double> wheel_max;   // mm/s
  Tolerances tol;
  // Violations of one kind on consecutive rows merge into one; this many are kept per kind
  // (the counts stay exact).
  size_t max_per_kind = 1000;
};

struct Violation {
  ViolationKind kind = ViolationKind::Heading;
  // The worst sample of a run of consecutive rows (or segments starting at them) in
  // violation; -1 for coverage, which is about the drawing, not rows.
  long row = -1;
  long first_row = -1, last_row = -1;
  size_t samples = 1;  // how many samples the run merges
  double t = std::numeric_limits<double>::quiet_NaN();
  double x = 0.0, y = 0.0;
  double amount = 0.0;  // what was measured (unit by kind: mm, rad, 1/mm, mm/s, mm/s^2, s)
  double limit = 0.0;   // what is allowed
  std::string message;  // e.g. "curvature 1/98.2 mm > 1/127 mm"
};

struct Coverage {
  double target_length = 0.0;    // L, after the kerf offset
  double excluded_length = 0.0;  // near reported unreachable stretches
  double covered_length = 0.0;   // within the tolerance of the path, excluded or not
  double fraction = 1.0;         // covered / (target - excluded), over the reachable part
  double fraction_of_all = 1.0;  // covered / target
  double longest_uncovered = 0.0;  // longest stretch neither covered nor excluded
  geometry::Point longest_at;      // its middle
  size_t samples = 0;
  size_t uncovered_stretches = 0;
};

struct CheckReport {
  // The values the checks used.
  double rmin = 0.0, kerf = 0.0, feed = 0.0;
  std::optional<double> accel, wheel_base, wheel_max;
  size_t unreachable_polylines = 0;

  size_t rows = 0;
  double duration = 0.0;
  double length_forward = 0.0, length_reverse = 0.0;
  double length_lifted = 0.0;  // between rows whose cut index differs (blade out of material)

  std::array<size_t, kViolationKindCount> counts{};  // samples in violation, per kind
  std::array<size_t, kCheckCount> checked{};         // samples examined, per check
  std::vector<Violation> violations;                 // by kind, then by row
  Coverage coverage;

  size_t count(Check c) const;  // samples in violation
  bool passed(Check c) const { return count(c) == 0; }
  bool ok() const;
};

// Runs every check. `target` is the drawing as read: the checker offsets it by half the kerf
// itself (kerf_line.hpp), never with the planner's geometry/offset. `unreachable` are the
// stretches the plan reports (excluded from coverage only). Throws std::invalid_argument for
// unusable parameters (Rmin <= 0, ...).
CheckReport check_trajectory(const formats::Trajectory& trajectory, const geometry::Outline& target,
                             const std::vector<geometry::Polyline>& unreachable, const CheckOptions& options);

// The `unreachable[].points` polylines of a plan summary (docs/formats.md, S.plan.json
// version 1). Throws formats::InputError for a missing or malformed file.
std::vector<geometry::Polyline> unreachable_from_plan(const std::string& plan_path);

}  // namespace kerf::check
