#include "executor/run_profile.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <string_view>
#include <utility>
#include <vector>
#include <toml++/toml.h>

#include "formats/input_error.hpp"

namespace kerf::executor {

namespace {

using formats::InputError;

template <class S, class Keys>
void read_table(const std::string& path, const toml::table& t, const std::string& name, S& s, Keys keys);

// Reads one table strictly: every key must be claimed, every value checked.
class TableReader {
 public:
  TableReader(const std::string& path, const toml::table& table, std::string name)
      : path_(path), table_(table), name_(std::move(name)) {}

  // Call after reading: any key nobody asked for is an error.
  void only(const std::vector<std::string_view>& keys) const {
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

  // One of names' words, given as the value it names.
  template <class T, size_t N>
  void choice(const char* key, T& out, const std::pair<const char*, T> (&names)[N]) const {
    const auto word = text(key);
    if (!word) return;
    std::string alternatives;
    for (size_t i = 0; i < N; ++i) {
      if (*word == names[i].first) {
        out = names[i].second;
        return;
      }
      alternatives += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + ('"' + std::string(names[i].first) + '"');
    }
    throw InputError(path_, where(*table_.get(key), key), "must be " + alternatives);
  }

  // A sub-table, read by `keys` as a table of its own.
  template <class T, class Keys>
  void table(const char* key, T& out, Keys keys) const {
    if (const toml::table* t = sub(key)) read_table(path_, *t, name_ + "." + key, out, keys);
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
constexpr std::pair<const char*, OiMode> kModes[] = {{"safe", OiMode::Safe}, {"full", OiMode::Full}};

// Every key of the executor's tables, named once with its range: `v` is a TableReader (it
// reads `s` from the file), a Describer (it lists `s`, const) or a KeyList (it only gathers
// the names, for TableReader::only). Checks that join two keys are the reader's, after.
template <class V, class S>
void link_keys(V& v, S& s) {
  v.integer("baud", s.baud, 300, 115200);
  v.choice("mode", s.mode, kModes);
  v.flag("sensors", s.sensors);
  v.number("silent_after", s.silent_after, 0.0, kInf, true);
  v.number("write_timeout", s.write_timeout, 0.0, kInf, true);
  v.number("startup_grace", s.startup_grace, 0.0, kInf);
}

template <class V, class S>
void pose_keys(V& v, S& s) {
  v.integer("port", s.port, 1, 65535);
  v.number("stale_after", s.stale_after, 0.0, kInf, true);
  v.number("jump_mm", s.jump_mm, 0.0, kInf, true);
  v.number("jump_rad", s.jump_rad, 0.0, kInf, true);
  v.number("min_quality", s.min_quality, 0.0, 1.0);
  v.number("latency", s.latency, 0.0, kInf);
}

template <class V, class S>
void calibration_keys(V& v, S& s) {
  v.number("left_gain", s.left_gain, 0.0, kInf, true);
  v.number("right_gain", s.right_gain, 0.0, kInf, true);
  v.number("left_offset", s.left_offset, -kInf, kInf);
  v.number("right_offset", s.right_offset, -kInf, kInf);
  v.number("dead_band", s.dead_band, 0.0, 500.0);
  v.flag("adapt", s.adapt);
}

template <class V, class S>
void control_keys(V& v, S& s) {
  v.integer("horizon", s.horizon, 1, 200);
  v.number("step", s.step, 0.0, 1.0, true);
  v.number("weight_cross_track", s.weights.cross_track, 0.0, kInf);
  v.number("weight_along_track", s.weights.along_track, 0.0, kInf);
  v.number("weight_heading", s.weights.heading, 0.0, kInf);
  v.number("weight_input", s.weights.input, 0.0, kInf, true);
  v.number("weight_rate", s.weights.rate, 0.0, kInf);
  v.integer("max_iterations", s.max_iterations, 1, 1000);
  v.number("abort_cross_track", s.abort_cross_track, 0.0, kInf, true);
  v.number("command_latency", s.command_latency, 0.0, kInf);
  v.number("watchdog_after", s.watchdog_after, 0.0, kInf, true);
  v.number("lag_full_rate", s.lag_full_rate, 0.0, kInf);
  v.number("lag_zero_rate", s.lag_zero_rate, 0.0, kInf, true);
  v.number("settle_speed", s.settle_speed, 0.0, kInf, true);
  v.number("settle_timeout", s.settle_timeout, 0.0, kInf);
  v.flag("prearm_reversals", s.prearm_reversals);
  v.number("prearm_max_speed", s.prearm_max_speed, 0.0, 500.0, true);
  v.number("resume_distance", s.resume_distance, 0.0, kInf, true);
  v.number("resume_heading", s.resume_heading, 0.0, kInf, true);
  v.table("calibration", s.calibration, [](auto& sub, auto& c) { calibration_keys(sub, c); });
}

// The names a table's keys function claims.
struct KeyList {
  std::vector<std::string_view> names;
  void integer(const char* key, const auto&...) { names.push_back(key); }
  void number(const char* key, const auto&...) { names.push_back(key); }
  void flag(const char* key, const auto&...) { names.push_back(key); }
  void choice(const char* key, const auto&...) { names.push_back(key); }
  void table(const char* key, const auto&...) { names.push_back(key); }
};

template <class S, class Keys>
void read_table(const std::string& path, const toml::table& t, const std::string& name, S& s, Keys keys) {
  KeyList list;
  keys(list, s);
  TableReader r(path, t, name);
  r.only(list.names);
  keys(r, s);
}

void read_link(const std::string& path, const toml::table& t, LinkSettings& link) {
  read_table(path, t, "link", link, [](auto& v, auto& s) { link_keys(v, s); });
  if (std::find(std::begin(kBauds), std::end(kBauds), link.baud) == std::end(kBauds))
    throw InputError(path, TableReader(path, t, "link").where(*t.get("baud"), "baud"),
                     "not a baud rate the Open Interface speaks");
}

void read_control(const std::string& path, const toml::table& t, ControlSettings& c) {
  read_table(path, t, "control", c, [](auto& v, auto& s) { control_keys(v, s); });
  if (c.lag_zero_rate <= c.lag_full_rate)
    throw InputError(path, "[control]", "lag_zero_rate must be larger than lag_full_rate");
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
    else if (key == "pose") read_table(path, *t, "pose", p.pose, [](auto& v, auto& s) { pose_keys(v, s); });
    else if (key == "control") read_control(path, *t, p.control);
    else throw InputError(path, line, "unknown table or key " + key);
  }
  return p;
}

}  // namespace kerf::executor

namespace kerf::executor {

namespace {

// Lists every key as "table.key value", in the order the keys functions name them.
class Describer {
 public:
  Describer(std::vector<std::string>& out, std::string table) : out_(out), table_(std::move(table)) {}

  void integer(const char* key, int v, const auto&... /*range*/) { line(key, std::to_string(v)); }
  void number(const char* key, double v, const auto&... /*range*/) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    line(key, buf);
  }
  void flag(const char* key, bool v) { line(key, v ? "true" : "false"); }
  template <class T, class Names>
  void choice(const char* key, T v, const Names& names) {
    for (const auto& [name, value] : names)
      if (value == v) line(key, name);
  }
  template <class T, class Keys>
  void table(const char* key, const T& s, Keys keys) {
    Describer sub(out_, table_ + "." + key);
    keys(sub, s);
  }

 private:
  void line(const char* key, const std::string& value) { out_.push_back(table_ + "." + key + " " + value); }
  std::vector<std::string>& out_;
  std::string table_;
};

}  // namespace

std::vector<std::string> describe(const RunProfile& p) {
  std::vector<std::string> out{"profile " + p.source, "robot.name " + p.robot.name};
  Describer robot(out, "robot");
  robot.number("wheel_base", p.robot.wheel_base);
  robot.number("wheel_max", p.robot.wheel_max);
  Describer dwell(out, "robot.reversal_dwell");
  dwell.number("slow_below", p.robot.reversal_dwell.slow_below);
  dwell.number("slow", p.robot.reversal_dwell.slow);
  dwell.number("intercept", p.robot.reversal_dwell.intercept);
  dwell.number("slope", p.robot.reversal_dwell.slope);
  Describer link(out, "link"), pose(out, "pose"), control(out, "control");
  link_keys(link, p.link);
  pose_keys(pose, p.pose);
  control_keys(control, p.control);
  return out;
}

}  // namespace kerf::executor
