// kerf check's entry point (check.hpp): the parameters in use, then the six checks in order,
// each in its own file (motion_check, reverse_check, part_check, coverage_check, limits_check).
#include "check/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "check/check_context.hpp"

namespace kerf::check {
namespace detail {

void measure_steps(Context& c) {
  const size_t n = c.rows.size();
  c.steps.resize(n > 0 ? n - 1 : 0);
  for (size_t i = 0; i + 1 < n; ++i) {
    const TrajectoryRow &a = c.rows[i], &b = c.rows[i + 1];
    Step& s = c.steps[i];
    s.chord = at(b) - at(a);
    s.length = geometry::norm(s.chord);
    s.lifted = a.cut != b.cut;
    s.still = s.length <= c.tol.still_distance;
    s.dtheta = b.theta - a.theta;
    const double unwrapped = wrap_pi(s.dtheta);
    if (std::abs(s.dtheta) > kPi && std::abs(unwrapped) <= 0.5 * kPi) s.dtheta = unwrapped;  // a 2 pi jump
    const double vs = c.tol.speed_resolution;
    const bool fwd = a.v > vs || b.v > vs, rev = a.v < -vs || b.v < -vs;
    if (s.lifted) {
      s.sigma = 0;
    } else if (fwd != rev) {
      s.sigma = fwd ? 1 : -1;
    } else if (fwd && rev) {
      s.sigma = a.v + b.v >= 0.0 ? 1 : -1;
    } else if (!s.still) {
      // Moving between two stopped rows: the chord says which way.
      const double th = a.theta + 0.5 * s.dtheta;
      s.sigma = geometry::dot(s.chord, Point{std::cos(th), std::sin(th)}) >= 0.0 ? 1 : -1;
    }
    if (s.lifted) {
      c.rep.length_lifted += s.length;
    } else if (s.sigma > 0) {
      c.rep.length_forward += s.length;
    } else if (s.sigma < 0) {
      c.rep.length_reverse += s.length;
    }
  }
  if (n > 0) c.rep.duration = c.rows.back().t - c.rows.front().t;
}

}  // namespace detail

namespace {

// The values the checks use: the options', else the trajectory's. Throws std::invalid_argument.
CheckReport parameters(const formats::TrajectoryMeta& m, const CheckOptions& opt) {
  CheckReport rep;
  rep.rmin = opt.rmin.value_or(m.rmin);
  rep.kerf = opt.kerf.value_or(m.kerf);
  rep.feed = opt.feed.value_or(m.feed);
  rep.accel = opt.accel ? opt.accel : m.accel;
  rep.wheel_base = opt.wheel_base ? opt.wheel_base : m.wheel_base;
  rep.wheel_max = opt.wheel_max ? opt.wheel_max : m.wheel_max;
  if (!(rep.rmin > 0.0) || !std::isfinite(rep.rmin)) throw std::invalid_argument("check: Rmin must be positive");
  if (!(rep.kerf >= 0.0) || !std::isfinite(rep.kerf)) throw std::invalid_argument("check: the kerf must be >= 0");
  if (!(rep.feed > 0.0) || !std::isfinite(rep.feed)) throw std::invalid_argument("check: feed must be positive");
  if (rep.accel && !(*rep.accel > 0.0)) throw std::invalid_argument("check: accel must be positive");
  if (rep.wheel_base && !(*rep.wheel_base > 0.0)) throw std::invalid_argument("check: wheel_base must be positive");
  if (rep.wheel_max && !(*rep.wheel_max > 0.0)) throw std::invalid_argument("check: wheel_max must be positive");
  return rep;
}

}  // namespace

const char* name(Check c) {
  // In the enum's order, which is docs/check.md's (Check already indexes kCheckCount arrays).
  static constexpr auto kNames = std::to_array({"motion", "curvature", "reverse", "part", "coverage", "limits"});
  static_assert(kNames.size() == kCheckCount);
  const auto i = static_cast<size_t>(c);
  return i < kNames.size() ? kNames[i] : "?";
}

const char* name(ViolationKind k) {
  switch (k) {
    case ViolationKind::Heading: return "heading";
    case ViolationKind::Pivot: return "pivot";
    case ViolationKind::ThetaJump: return "theta_jump";
    case ViolationKind::Curvature: return "curvature";
    case ViolationKind::KappaColumn: return "kappa_column";
    case ViolationKind::ReverseOffKerf: return "reverse_off_kerf";
    case ViolationKind::ReverseHeading: return "reverse_heading";
    case ViolationKind::EntersPart: return "enters_part";
    case ViolationKind::Uncovered: return "uncovered";
    case ViolationKind::TimeOrder: return "time_order";
    case ViolationKind::Speed: return "speed";
    case ViolationKind::Accel: return "accel";
    case ViolationKind::WheelSpeed: return "wheel_speed";
    case ViolationKind::DirSign: return "dir_sign";
    case ViolationKind::Label: return "label";
  }
  return "?";
}

Check check_of(ViolationKind k) {
  switch (k) {
    case ViolationKind::Heading:
    case ViolationKind::Pivot:
    case ViolationKind::ThetaJump: return Check::Motion;
    case ViolationKind::Curvature:
    case ViolationKind::KappaColumn: return Check::Curvature;
    case ViolationKind::ReverseOffKerf:
    case ViolationKind::ReverseHeading: return Check::Reverse;
    case ViolationKind::EntersPart: return Check::Part;
    case ViolationKind::Uncovered: return Check::Coverage;
    default: return Check::Limits;
  }
}

size_t CheckReport::count(Check c) const {
  size_t n = 0;
  for (size_t k = 0; k < kViolationKindCount; ++k)
    if (check_of(static_cast<ViolationKind>(k)) == c) n += counts[k];
  return n;
}

bool CheckReport::ok() const {
  for (size_t n : counts)
    if (n) return false;
  return true;
}

CheckReport check_trajectory(const formats::Trajectory& trajectory, const geometry::Outline& target,
                             const std::vector<geometry::Polyline>& unreachable, const CheckOptions& options) {
  CheckReport rep = parameters(trajectory.meta, options);
  rep.unreachable_polylines = unreachable.size();
  rep.rows = trajectory.rows.size();
  detail::Recorder rec(rep, options.max_per_kind);
  detail::Context c{trajectory.rows, options.tol, rep, rec, {}, 1.0 / rep.rmin};
  detail::measure_steps(c);
  detail::check_motion_and_curvature(c);
  detail::check_reverse(c);
  const detail::Material material(target);
  detail::check_part(c, material);
  detail::check_coverage(c, material, target, unreachable);
  detail::check_limits(c);
  rec.finish();
  return rep;
}

}  // namespace kerf::check
