#include "sim/sim_profile.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string_view>
#include <toml++/toml.h>

#include "formats/input_error.hpp"

namespace kerf::sim {

namespace {

using formats::InputError;

std::string at_line(const toml::node& n, std::string_view key) {
  return "line " + std::to_string(n.source().begin.line) + " (" + std::string(key) + ")";
}

enum class Range { Any, NonNegative, Positive };

double read_number(const std::string& path, const toml::table& t, std::string_view key,
                   double fallback, Range range) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  const auto v = n->value<double>();
  if (!v || !std::isfinite(*v)) throw InputError(path, at_line(*n, key), "must be a number");
  if (range == Range::NonNegative && *v < 0) throw InputError(path, at_line(*n, key), "must be >= 0");
  if (range == Range::Positive && !(*v > 0))
    throw InputError(path, at_line(*n, key), "must be a positive number");
  return *v;
}

// A misspelt key would silently keep its default: name it instead.
void only_keys(const std::string& path, const toml::table& t, std::string_view table,
               std::initializer_list<std::string_view> keys) {
  for (const auto& [k, node] : t) {
    if (std::find(keys.begin(), keys.end(), k.str()) == keys.end())
      throw InputError(path, "line " + std::to_string(node.source().begin.line),
                       "unknown key " + std::string(k.str()) + " in [" + std::string(table) + "]");
  }
}

const toml::table* sub_table(const std::string& path, const toml::table& t, std::string_view key) {
  const toml::node* n = t.get(key);
  if (!n) return nullptr;
  const toml::table* sub = n->as_table();
  if (!sub) throw InputError(path, at_line(*n, key), "must be a table");
  return sub;
}

void read_motor(const std::string& path, const toml::table& sim, SimProfile& p) {
  const toml::table* m = sub_table(path, sim, "motor");
  if (!m) return;
  only_keys(path, *m, "sim.motor", {"dead_band", "saturation", "tau"});
  for (MotorProfile* w : {&p.left, &p.right}) {
    w->dead_band = read_number(path, *m, "dead_band", w->dead_band, Range::NonNegative);
    w->saturation = read_number(path, *m, "saturation", w->saturation, Range::Positive);
    w->tau = read_number(path, *m, "tau", w->tau, Range::NonNegative);
  }
}

void read_wheel(const std::string& path, const toml::table& sim, std::string_view key,
                MotorProfile& w) {
  const toml::table* t = sub_table(path, sim, key);
  if (!t) return;
  only_keys(path, *t, "sim." + std::string(key), {"gain", "offset"});
  w.gain = read_number(path, *t, "gain", w.gain, Range::Positive);
  w.offset = read_number(path, *t, "offset", w.offset, Range::Any);
}

void read_dwell(const std::string& path, const toml::table& sim, SimProfile& p) {
  const toml::table* d = sub_table(path, sim, "reversal_dwell");
  if (!d) return;
  only_keys(path, *d, "sim.reversal_dwell", {"slow_below", "slow", "intercept", "slope"});
  formats::DwellLaw law = p.left.reversal_dwell;
  law.slow_below = read_number(path, *d, "slow_below", law.slow_below, Range::NonNegative);
  law.slow = read_number(path, *d, "slow", law.slow, Range::NonNegative);
  law.intercept = read_number(path, *d, "intercept", law.intercept, Range::Any);
  law.slope = read_number(path, *d, "slope", law.slope, Range::Any);
  p.left.reversal_dwell = p.right.reversal_dwell = law;
}

void read_pose(const std::string& path, const toml::table& sim, SimProfile& p) {
  const toml::table* t = sub_table(path, sim, "pose");
  if (!t) return;
  only_keys(path, *t, "sim.pose", {"latency", "sigma_xy", "sigma_theta", "rate"});
  p.pose_latency = read_number(path, *t, "latency", p.pose_latency, Range::NonNegative);
  p.pose_sigma_xy = read_number(path, *t, "sigma_xy", p.pose_sigma_xy, Range::NonNegative);
  p.pose_sigma_theta = read_number(path, *t, "sigma_theta", p.pose_sigma_theta, Range::NonNegative);
  p.pose_rate = read_number(path, *t, "rate", p.pose_rate, Range::Positive);
  // The simulator steps at 1 kHz: a faster feed would repeat poses.
  constexpr double kMaxPoseRate = 1000.0;
  if (p.pose_rate > kMaxPoseRate)
    throw InputError(path, at_line(*t->get("rate"), "rate"), "must be at most 1000 Hz");
}

toml::table parse(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, "line " + std::to_string(e.source().begin.line),
                     std::string(e.description()));
  }
}

}  // namespace

SimProfile read_sim_profile(const std::string& path) {
  const toml::table doc = parse(path);
  const toml::table* sim = doc["sim"].as_table();
  if (!sim) throw InputError(path, "", "no [sim] table");
  only_keys(path, *sim, "sim",
            {"name", "wheel_base", "link_latency", "motor", "left", "right", "reversal_dwell", "pose"});
  SimProfile p;
  if (const toml::node* n = sim->get("name")) {
    const auto name = n->value<std::string>();
    if (!name || name->empty()) throw InputError(path, at_line(*n, "name"), "must be a non-empty string");
    p.name = *name;
  }
  p.wheel_base = read_number(path, *sim, "wheel_base", p.wheel_base, Range::Positive);
  p.link_latency = read_number(path, *sim, "link_latency", p.link_latency, Range::NonNegative);
  read_motor(path, *sim, p);
  read_wheel(path, *sim, "left", p.left);
  read_wheel(path, *sim, "right", p.right);
  read_dwell(path, *sim, p);
  read_pose(path, *sim, p);
  return p;
}

std::string describe(const SimProfile& p) {
  std::ostringstream s;
  s.precision(10);
  const auto wheel = [&s](const char* side, const MotorProfile& m) {
    s << side << ".gain " << m.gain << '\n' << side << ".offset " << m.offset << '\n'
      << side << ".dead_band " << m.dead_band << '\n' << side << ".saturation " << m.saturation << '\n'
      << side << ".tau " << m.tau << '\n';
  };
  s << "name " << p.name << '\n' << "wheel_base " << p.wheel_base << '\n';
  wheel("left", p.left);
  wheel("right", p.right);
  const formats::DwellLaw& d = p.left.reversal_dwell;
  s << "reversal_dwell.slow_below " << d.slow_below << '\n' << "reversal_dwell.slow " << d.slow << '\n'
    << "reversal_dwell.intercept " << d.intercept << '\n' << "reversal_dwell.slope " << d.slope << '\n'
    << "link_latency " << p.link_latency << '\n' << "pose.latency " << p.pose_latency << '\n'
    << "pose.sigma_xy " << p.pose_sigma_xy << '\n' << "pose.sigma_theta " << p.pose_sigma_theta << '\n'
    << "pose.rate " << p.pose_rate << '\n';
  return s.str();
}

}  // namespace kerf::sim
