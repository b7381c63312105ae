#include "formats/profile.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <string_view>
#include <toml++/toml.h>

#include "formats/input_error.hpp"

namespace kerf::formats {

ToolProfile default_tool_profile() { return ToolProfile{}; }

double rmin_from_blade(double depth_mm, double max_angle_deg) {
  if (!(depth_mm > 0) || !(max_angle_deg > 0) || !(max_angle_deg < 90))
    throw std::invalid_argument("blade depth must be > 0 mm and the blade angle within (0, 90) degrees");
  return depth_mm / std::tan(max_angle_deg * std::numbers::pi / 180.0);
}

namespace {

double positive(const std::string& path, const toml::table& t, const char* key, double fallback,
                bool allow_zero = false) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  const auto v = n->value<double>();
  if (!v || !std::isfinite(*v) || *v < 0 || (!allow_zero && *v == 0))
    throw InputError(path, "line " + std::to_string(n->source().begin.line) + " (" + key + ")",
                     allow_zero ? "must be a number >= 0" : "must be a positive number");
  return *v;
}

double number(const std::string& path, const toml::table& t, const char* key, double fallback) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  const auto v = n->value<double>();
  if (!v || !std::isfinite(*v))
    throw InputError(path, "line " + std::to_string(n->source().begin.line) + " (" + key + ")",
                     "must be a number");
  return *v;
}

// A misspelt key would silently keep its default: name it instead.
void only_keys(const std::string& path, const toml::table& t, const char* table,
               std::initializer_list<std::string_view> keys) {
  for (const auto& [k, node] : t) {
    if (std::find(keys.begin(), keys.end(), k.str()) == keys.end())
      throw InputError(path, "line " + std::to_string(node.source().begin.line),
                       "unknown key " + std::string(k.str()) + " in [" + table + "]");
  }
}

toml::table parse(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a profile");
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such file");
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw InputError(path, "line " + std::to_string(where.line), std::string(e.description()));
  }
}

bool flag(const std::string& path, const toml::table& t, const char* key, bool fallback) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  const auto v = n->value<bool>();
  if (!v)
    throw InputError(path, "line " + std::to_string(n->source().begin.line) + " (" + key + ")",
                     "must be true or false");
  return *v;
}

}  // namespace

ToolProfile read_tool_profile(const std::string& path) {
  const toml::table doc = parse(path);
  const toml::table* tool = doc["tool"].as_table();
  if (!tool) throw InputError(path, "", "no [tool] table");
  ToolProfile p;
  if (auto name = (*tool)["name"].value<std::string>()) p.name = *name;
  // Rmin directly, or from blade_depth with max_blade_angle. blade_depth may also come with
  // rmin alone: then it only sets the blade angle phi = atan(l * kappa) for the time law.
  const bool has_rmin = tool->contains("rmin");
  const bool has_angle = tool->contains("max_blade_angle");
  if (has_rmin && has_angle)
    throw InputError(path, "[tool]", "give rmin or blade_depth with max_blade_angle, not both");
  if (has_angle) {
    const double depth = positive(path, *tool, "blade_depth", NAN);
    const double angle = positive(path, *tool, "max_blade_angle", NAN);
    if (std::isnan(depth) || std::isnan(angle))
      throw InputError(path, "[tool]", "blade_depth and max_blade_angle go together");
    if (angle >= 90) throw InputError(path, "[tool] max_blade_angle", "must be below 90 degrees");
    p.rmin = rmin_from_blade(depth, angle);
    p.blade_depth = depth;
  } else {
    if (tool->contains("blade_depth") && !has_rmin)
      throw InputError(path, "[tool]", "blade_depth and max_blade_angle go together (or give rmin)");
    p.rmin = positive(path, *tool, "rmin", p.rmin);
    p.blade_depth = positive(path, *tool, "blade_depth", p.blade_depth);
  }
  p.feed = positive(path, *tool, "feed", p.feed);
  p.kerf = positive(path, *tool, "kerf", p.kerf, true);
  p.can_lift = flag(path, *tool, "can_lift", p.can_lift);
  p.drills = flag(path, *tool, "drills", p.drills);
  return p;
}

double DwellLaw::at(double speed) const {
  const double s = std::abs(speed);
  return s < slow_below ? slow : std::max(0.0, intercept + slope * s);
}

RobotProfile default_robot_profile() { return RobotProfile{}; }

RobotProfile read_robot_profile(const std::string& path) {
  const toml::table doc = parse(path);
  const toml::table* robot = doc["robot"].as_table();
  if (!robot) throw InputError(path, "", "no [robot] table");
  only_keys(path, *robot, "robot",
            {"name", "wheel_base", "wheel_max", "accel", "steer_rate", "cut_change_time", "reversal_dwell"});
  RobotProfile p;
  if (const toml::node* n = robot->get("name")) {
    const auto name = n->value<std::string>();
    if (!name || name->empty())
      throw InputError(path, "line " + std::to_string(n->source().begin.line) + " (name)", "must be a non-empty string");
    p.name = *name;
  }
  p.wheel_base = positive(path, *robot, "wheel_base", p.wheel_base);
  p.wheel_max = positive(path, *robot, "wheel_max", p.wheel_max);
  p.accel = positive(path, *robot, "accel", p.accel);
  // deg/s in the file (people think of blade angles in degrees), rad/s inside; 0 = instant.
  const double deg = std::numbers::pi / 180.0;
  p.steer_rate = positive(path, *robot, "steer_rate", p.steer_rate / deg, true) * deg;
  p.cut_change_time = positive(path, *robot, "cut_change_time", p.cut_change_time, true);
  if (const toml::node* n = robot->get("reversal_dwell")) {
    const toml::table* d = n->as_table();
    if (!d)
      throw InputError(path, "line " + std::to_string(n->source().begin.line) + " (reversal_dwell)", "must be a table");
    only_keys(path, *d, "robot.reversal_dwell", {"slow_below", "slow", "intercept", "slope"});
    p.reversal_dwell.slow_below = positive(path, *d, "slow_below", p.reversal_dwell.slow_below, true);
    p.reversal_dwell.slow = positive(path, *d, "slow", p.reversal_dwell.slow, true);
    p.reversal_dwell.intercept = number(path, *d, "intercept", p.reversal_dwell.intercept);
    p.reversal_dwell.slope = number(path, *d, "slope", p.reversal_dwell.slope);
  }
  return p;
}

}  // namespace kerf::formats
