#include "executor/run_profile.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <initializer_list>
#include <string_view>
#include <toml++/toml.h>

#include "formats/input_error.hpp"

namespace kerf::executor {

namespace {

using formats::InputError;

// Reads one table strictly: every key must be claimed, every value checked.
class TableReader {
 public:
  TableReader(const std::string& path, const toml::table& table, std::string name)
      : path_(path), table_(table), name_(std::move(name)) {}

  // Call after reading: any key nobody asked for is an error.
  void only(std::initializer_list<std::string_view> keys) const {
    for (const auto& [k, node] : table_) {
      if (std::find(keys.begin(), keys.end(), k.str()) == keys.end())
        throw InputError(path_, where(node, std::string(k.str())),
                         "unknown key " + std::string(k.str()) + " in [" + name_ + "]");
    }
  }

  // A finite number in [lo, hi] (open at lo when lo_open).
  void number(const char* key, double& out, double lo, double hi, bool lo_open = false) const {
    const toml::node* n = table_.get(key);
    if (!n) return;
    const auto v = n->value<double>();
    const bool ok = v && std::isfinite(*v) && (lo_open ? *v > lo : *v >= lo) && *v <= hi;
    if (!ok)
      throw InputError(path_, where(*n, key),
                       "must be a number " + std::string(lo_open ? "> " : ">= ") + fmt(lo) +
                           (std::isinf(hi) ? "" : " and <= " + fmt(hi)));
    out = *v;
  }

  void integer(const char* key, int& out, int lo, int hi) const {
    const toml::node* n = table_.get(key);
    if (!n) return;
    const auto v = n->value_exact<int64_t>();
    if (!v || *v < lo || *v > hi)
      throw InputError(path_, where(*n, key),
                       "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out = static_cast<int>(*v);
  }

  void flag(const char* key, bool& out) const {
    const toml::node* n = table_.get(key);
    if (!n) return;
    const auto v = n->value_exact<bool>();
    if (!v) throw InputError(path_, where(*n, key), "must be true or false");
    out = *v;
  }

  std::optional<std::string> text(const char* key) const {
    const toml::node* n = table_.get(key);
    if (!n) return std::nullopt;
    const auto v = n->value_exact<std::string>();
    if (!v) throw InputError(path_, where(*n, key), "must be a string");
    return *v;
  }

  const toml::table* sub(const char* key) const {
    const toml::node* n = table_.get(key);
    if (!n) return nullptr;
    if (!n->as_table()) throw InputError(path_, where(*n, key), "must be a table");
    return n->as_table();
  }

  std::string where(const toml::node& n, const std::string& key) const {
    return "line " + std::to_string(n.source().begin.line) + " (" + name_ + "." + key + ")";
  }

 private:
  static std::string fmt(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  const std::string& path_;
  const toml::table& table_;
  std::string name_;
};

constexpr double kInf = INFINITY;
// Baud rates termios can set and an Open Interface robot speaks.
constexpr int kBauds[] = {300, 600, 1200, 2400, 4800, 9600, 14400, 19200, 28800, 38400, 57600, 115200};

void read_link(const std::string& path, const toml::table& t, LinkSettings& link) {
  TableReader r(path, t, "link");
  r.only({"baud", "mode", "sensors", "silent_after", "write_timeout", "startup_grace"});
  r.integer("baud", link.baud, 300, 115200);
  if (std::find(std::begin(kBauds), std::end(kBauds), link.baud) == std::end(kBauds))
    throw InputError(path, r.where(*t.get("baud"), "baud"), "not a baud rate the Open Interface speaks");
  if (const auto mode = r.text("mode")) {
    if (*mode == "safe") link.mode = OiMode::Safe;
    else if (*mode == "full") link.mode = OiMode::Full;
    else throw InputError(path, r.where(*t.get("mode"), "mode"), "must be \"safe\" or \"full\"");
  }
  r.flag("sensors", link.sensors);
  r.number("silent_after", link.silent_after, 0.0, kInf, true);
  r.number("write_timeout", link.write_timeout, 0.0, kInf, true);
  r.number("startup_grace", link.startup_grace, 0.0, kInf);
}

void read_pose(const std::string& path, const toml::table& t, PoseSettings& pose) {
  TableReader r(path, t, "pose");
  r.only({"port", "stale_after", "jump_mm", "jump_rad", "min_quality", "latency"});
  r.integer("port", pose.port, 1, 65535);
  r.number("stale_after", pose.stale_after, 0.0, kInf, true);
  r.number("jump_mm", pose.jump_mm, 0.0, kInf, true);
  r.number("jump_rad", pose.jump_rad, 0.0, kInf, true);
  r.number("min_quality", pose.min_quality, 0.0, 1.0);
  r.number("latency", pose.latency, 0.0, kInf);
}

void read_calibration(const std::string& path, const toml::table& t, WheelCalibrationSettings& c) {
  TableReader r(path, t, "control.calibration");
  r.only({"left_gain", "right_gain", "left_offset", "right_offset", "dead_band", "adapt"});
  r.number("left_gain", c.left_gain, 0.0, kInf, true);
  r.number("right_gain", c.right_gain, 0.0, kInf, true);
  r.number("left_offset", c.left_offset, -kInf, kInf);
  r.number("right_offset", c.right_offset, -kInf, kInf);
  r.number("dead_band", c.dead_band, 0.0, 500.0);
  r.flag("adapt", c.adapt);
}

void read_control(const std::string& path, const toml::table& t, ControlSettings& c) {
  TableReader r(path, t, "control");
  r.only({"horizon", "step", "weight_cross_track", "weight_along_track", "weight_heading",
          "weight_input", "weight_rate", "max_iterations", "abort_cross_track", "command_latency",
          "watchdog_after", "lag_full_rate", "lag_zero_rate", "settle_speed", "settle_timeout", "prearm_reversals", "prearm_max_speed",
          "resume_distance", "resume_heading", "calibration"});
  r.integer("horizon", c.horizon, 1, 200);
  r.number("step", c.step, 0.0, 1.0, true);
  r.number("weight_cross_track", c.weights.cross_track, 0.0, kInf);
  r.number("weight_along_track", c.weights.along_track, 0.0, kInf);
  r.number("weight_heading", c.weights.heading, 0.0, kInf);
  r.number("weight_input", c.weights.input, 0.0, kInf, true);
  r.number("weight_rate", c.weights.rate, 0.0, kInf);
  r.integer("max_iterations", c.max_iterations, 1, 1000);
  r.number("abort_cross_track", c.abort_cross_track, 0.0, kInf, true);
  r.number("command_latency", c.command_latency, 0.0, kInf);
  r.number("watchdog_after", c.watchdog_after, 0.0, kInf, true);
  r.number("lag_full_rate", c.lag_full_rate, 0.0, kInf);
  r.number("lag_zero_rate", c.lag_zero_rate, 0.0, kInf, true);
  if (c.lag_zero_rate <= c.lag_full_rate)
    throw InputError(path, "[control]", "lag_zero_rate must be larger than lag_full_rate");
  r.number("settle_speed", c.settle_speed, 0.0, kInf, true);
  r.number("settle_timeout", c.settle_timeout, 0.0, kInf);
  r.flag("prearm_reversals", c.prearm_reversals);
  r.number("prearm_max_speed", c.prearm_max_speed, 0.0, 500.0, true);
  r.number("resume_distance", c.resume_distance, 0.0, kInf, true);
  r.number("resume_heading", c.resume_heading, 0.0, kInf, true);
  if (const toml::table* cal = r.sub("calibration")) read_calibration(path, *cal, c.calibration);
  if (c.watchdog_after < c.step)
    throw InputError(path, "[control]", "watchdog_after must be at least one step");
}

toml::table parse(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, "line " + std::to_string(e.source().begin.line), std::string(e.description()));
  }
}

}  // namespace

RunProfile default_run_profile() {
  RunProfile p;
  p.robot = formats::default_robot_profile();
  return p;
}

RunProfile read_run_profile(const std::string& path) {
  RunProfile p = default_run_profile();
  p.robot = formats::read_robot_profile(path);
  p.source = path;
  const toml::table doc = parse(path);
  for (const auto& [k, node] : doc) {
    const std::string key(k.str());
    if (key == "robot" || key == "tool") continue;
    const toml::table* t = node.as_table();
    const std::string line = "line " + std::to_string(node.source().begin.line);
    if (!t && (key == "link" || key == "pose" || key == "control"))
      throw InputError(path, line + " (" + key + ")", "must be a table");
    if (key == "link") read_link(path, *t, p.link);
    else if (key == "pose") read_pose(path, *t, p.pose);
    else if (key == "control") read_control(path, *t, p.control);
    else throw InputError(path, line, "unknown table or key " + key);
  }
  return p;
}

}  // namespace kerf::executor

namespace kerf::executor {

std::vector<std::string> describe(const RunProfile& p) {
  std::vector<std::string> out;
  auto num = [&out](const std::string& key, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    out.push_back(key + " " + buf);
  };
  auto flag = [&out](const std::string& key, bool v) { out.push_back(key + (v ? " true" : " false")); };
  out.push_back("profile " + p.source);
  out.push_back("robot.name " + p.robot.name);
  num("robot.wheel_base", p.robot.wheel_base);
  num("robot.wheel_max", p.robot.wheel_max);
  num("robot.reversal_dwell.slow_below", p.robot.reversal_dwell.slow_below);
  num("robot.reversal_dwell.slow", p.robot.reversal_dwell.slow);
  num("robot.reversal_dwell.intercept", p.robot.reversal_dwell.intercept);
  num("robot.reversal_dwell.slope", p.robot.reversal_dwell.slope);
  num("link.baud", p.link.baud);
  out.push_back(std::string("link.mode ") + (p.link.mode == OiMode::Full ? "full" : "safe"));
  flag("link.sensors", p.link.sensors);
  num("link.silent_after", p.link.silent_after);
  num("link.write_timeout", p.link.write_timeout);
  num("pose.port", p.pose.port);
  num("pose.stale_after", p.pose.stale_after);
  num("pose.jump_mm", p.pose.jump_mm);
  num("pose.jump_rad", p.pose.jump_rad);
  num("pose.min_quality", p.pose.min_quality);
  num("pose.latency", p.pose.latency);
  const ControlSettings& c = p.control;
  num("control.horizon", c.horizon);
  num("control.step", c.step);
  num("control.weight_cross_track", c.weights.cross_track);
  num("control.weight_along_track", c.weights.along_track);
  num("control.weight_heading", c.weights.heading);
  num("control.weight_input", c.weights.input);
  num("control.weight_rate", c.weights.rate);
  num("control.max_iterations", c.max_iterations);
  num("control.abort_cross_track", c.abort_cross_track);
  num("control.command_latency", c.command_latency);
  num("control.watchdog_after", c.watchdog_after);
  num("control.lag_full_rate", c.lag_full_rate);
  num("control.lag_zero_rate", c.lag_zero_rate);
  num("control.settle_speed", c.settle_speed);
  num("control.settle_timeout", c.settle_timeout);
  flag("control.prearm_reversals", c.prearm_reversals);
  num("control.prearm_max_speed", c.prearm_max_speed);
  num("control.calibration.left_gain", c.calibration.left_gain);
  num("control.calibration.right_gain", c.calibration.right_gain);
  num("control.calibration.left_offset", c.calibration.left_offset);
  num("control.calibration.right_offset", c.calibration.right_offset);
  num("control.calibration.dead_band", c.calibration.dead_band);
  flag("control.calibration.adapt", c.calibration.adapt);
  return out;
}

}  // namespace kerf::executor
