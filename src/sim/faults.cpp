#include "sim/faults.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace kerf::sim {

namespace {

double parse_number(std::string_view text, const std::string& spec, const char* what) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
    throw FaultSpecError("bad fault '" + spec + "': " + what + " '" + std::string(text) +
                         "' is not a number");
  return v;
}

Side parse_side(std::string_view text, const std::string& spec, bool allow_both) {
  if (text == "left") return Side::Left;
  if (text == "right") return Side::Right;
  if (allow_both && text == "both") return Side::Both;
  throw FaultSpecError("bad fault '" + spec + "': wheel '" + std::string(text) + "' must be left" +
                       (allow_both ? ", right or both" : " or right"));
}

FaultKind parse_kind(std::string_view name, const std::string& spec) {
  if (name == "pose-stop") return FaultKind::PoseStop;
  if (name == "pose-jump") return FaultKind::PoseJump;
  if (name == "wheel-stall") return FaultKind::WheelStall;
  if (name == "serial-freeze") return FaultKind::SerialFreeze;
  if (name == "bump") return FaultKind::Bump;
  if (name == "wheel-drop") return FaultKind::WheelDrop;
  throw FaultSpecError("bad fault '" + spec + "': unknown kind '" + std::string(name) +
                       "' (pose-stop, pose-jump, wheel-stall, serial-freeze, bump, wheel-drop)");
}

void parse_argument(Fault& f, std::string_view arg, const std::string& spec) {
  switch (f.kind) {
    case FaultKind::PoseStop:
      throw FaultSpecError("bad fault '" + spec + "': pose-stop takes no argument");
    case FaultKind::PoseJump: f.jump_mm = parse_number(arg, spec, "jump"); break;
    case FaultKind::WheelStall: f.side = parse_side(arg, spec, false); break;
    case FaultKind::Bump:
    case FaultKind::WheelDrop: f.side = parse_side(arg, spec, true); break;
    case FaultKind::SerialFreeze:
      f.duration = parse_number(arg, spec, "duration");
      if (!(f.duration > 0)) throw FaultSpecError("bad fault '" + spec + "': duration must be > 0 s");
      break;
  }
}

bool active(const Fault& f, FaultKind kind, double t) { return f.kind == kind && t >= f.at; }

std::uint8_t bits(Side side, std::uint8_t left, std::uint8_t right) {
  return side == Side::Left ? left : side == Side::Right ? right : static_cast<std::uint8_t>(left | right);
}

}  // namespace

Fault parse_fault(const std::string& spec) {
  const std::string_view s(spec);
  const auto at = s.find('@');
  if (at == std::string_view::npos)
    throw FaultSpecError("bad fault '" + spec + "': expected KIND@T[:ARG], e.g. pose-stop@12.5");
  Fault f;
  f.spec = spec;
  f.kind = parse_kind(s.substr(0, at), spec);
  if (f.kind == FaultKind::Bump || f.kind == FaultKind::WheelDrop) f.side = Side::Both;
  const std::string_view rest = s.substr(at + 1);
  const auto colon = rest.find(':');
  f.at = parse_number(rest.substr(0, colon), spec, "time");
  if (f.at < 0) throw FaultSpecError("bad fault '" + spec + "': time must be >= 0 s");
  if (colon != std::string_view::npos) parse_argument(f, rest.substr(colon + 1), spec);
  return f;
}

bool FaultSchedule::pose_stopped(double t) const {
  for (const Fault& f : faults_)
    if (active(f, FaultKind::PoseStop, t)) return true;
  return false;
}

double FaultSchedule::pose_shift_x(double t) const {
  double shift = 0;
  for (const Fault& f : faults_)
    if (active(f, FaultKind::PoseJump, t)) shift += f.jump_mm;
  return shift;
}

bool FaultSchedule::serial_frozen(double t) const {
  for (const Fault& f : faults_)
    if (active(f, FaultKind::SerialFreeze, t) && t < f.at + f.duration) return true;
  return false;
}

double FaultSchedule::serial_thaw(double t) const {
  double thaw = t;
  // Overlapping freezes chain: thaw when none is left in effect.
  for (bool moved = true; moved;) {
    moved = false;
    for (const Fault& f : faults_)
      if (active(f, FaultKind::SerialFreeze, thaw) && thaw < f.at + f.duration) {
        thaw = f.at + f.duration;
        moved = true;
      }
  }
  return thaw;
}

Hazards FaultSchedule::hazards(double t) const {
  Hazards h;
  for (const Fault& f : faults_) {
    if (t < f.at) continue;
    if (f.kind == FaultKind::WheelStall) (f.side == Side::Right ? h.stall_right : h.stall_left) = true;
    if (f.kind == FaultKind::Bump) h.bumps |= bits(f.side, packet::kBumpLeft, packet::kBumpRight);
    if (f.kind == FaultKind::WheelDrop) h.drops |= bits(f.side, packet::kDropLeft, packet::kDropRight);
  }
  return h;
}

}  // namespace kerf::sim
