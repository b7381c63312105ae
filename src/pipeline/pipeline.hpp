// One drawing through the whole tool chain, in memory: read -> plan -> time -> export. `kerf
// plan` and the tests call the same function, so what the tests check is what the CLI writes.
//
// Use:
//   1. Settings s = settings_for(tool, robot);  (or Settings{} for the built-in defaults)
//      then adjust s.read, s.planner, s.timing as the options say;
//   2. Result r = run(input, s, outputs);  (outputs: which files' bytes to make, may be empty)
//   3. write_outputs(r, stem, outputs, s.output_threads) writes STEM.traj.csv, STEM.gcode, ...
//   or, for 2 and 3 at once, run_and_write(input, s, outputs, stem), which makes each file as
//   soon as its bytes are rendered, while the other outputs render (what kerf plan calls).
// The outputs are rendered, and their files made, side by side on s.output_threads threads
// (concurrent.hpp): the same bytes as one after the other. Every file is made whole under a
// temporary name first, and they are renamed into place only once all are complete.
// It does NOT print, choose file names, check the plan (src/check does) or catch errors:
// formats::InputError, geometry::GeometryError and formats::WriteError reach the caller.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "exporters/gcode.hpp"
#include "exporters/plan_json.hpp"
#include "exporters/report.hpp"
#include "formats/drawing.hpp"
#include "formats/profile.hpp"
#include "formats/trajectory.hpp"
#include "planner/config.hpp"
#include "planner/plan.hpp"
#include "timing/timing.hpp"

namespace kerf::pipeline {

// Every file a plan can be written to, in the order a summary lists them.
enum class Output { Trajectory, Gcode, PlanJson, Svg, Pdf, Png, Viewer };
inline constexpr Output kAllOutputs[] = {Output::Trajectory, Output::Gcode, Output::PlanJson, Output::Svg,
                                         Output::Pdf,        Output::Png,   Output::Viewer};

const char* extension(Output o);  // "traj.csv", "gcode", "plan.json", "svg", "pdf", "png", "html"

// The outputs chosen, as a set.
struct Outputs {
  bool on[std::size(kAllOutputs)] = {};
  bool has(Output o) const { return on[static_cast<size_t>(o)]; }
  void add(Output o) { on[static_cast<size_t>(o)] = true; }
  std::vector<exporters::ReportFormat> reports() const;  // Svg, Pdf, Png among them
};

// "traj,gcode,json,svg,pdf,png,html" (the --formats list: any subset, any order; the report
// formats as exporters::parse_report_formats reads them). Throws std::invalid_argument
// naming the bad entry.
Outputs parse_outputs(const std::string& list);

struct Settings {
  formats::ReadOptions read;
  planner::PlannerConfig planner;
  timing::TimingConfig timing;
  exporters::GcodeOptions gcode;  // names the tool and robot in the program's header
  std::string tool_name;          // for the trajectory's metadata and the report
  std::string robot_name;
  std::string kerf_version = KERF_VERSION;
  // Threads that render the outputs side by side (1: one after the other). kerf plan gives
  // each of its -j files an equal share of the cores.
  unsigned output_threads = 1;
};

// The planner, timing and G-code settings of a tool on a robot; reading stays at its defaults.
Settings settings_for(const formats::ToolProfile& tool, const formats::RobotProfile& robot);

struct Result {
  formats::Drawing drawing;
  planner::Plan plan;
  formats::Trajectory trajectory;
  exporters::PlanSource source;  // what plan.json and the report say about the input
  // The bytes of the chosen outputs (empty when not chosen; the trajectory is written from
  // `trajectory`).
  std::string plan_json, gcode, viewer;
  std::vector<std::pair<exporters::ReportFormat, std::string>> reports;
};

// Reads `input`, plans, times, and renders the chosen outputs. Writes nothing.
Result run(const std::string& input, const Settings& settings, const Outputs& outputs);

// Writes the chosen outputs beside `stem` (STEM.traj.csv, ...) on up to `threads` threads:
// each made whole under a temporary name, then all renamed into place. Throws
// formats::WriteError (the first failing file in the order above) once every file has ended,
// with every target as it was (but after a failed rename, which is past every write).
void write_outputs(const Result& result, const std::string& stem, const Outputs& outputs, unsigned threads = 1);

// run() and write_outputs() in one, on settings.output_threads threads: each file is made
// (under its temporary name) as soon as its bytes are, while the other outputs render, and all
// are renamed into place at the end. Throws as both do, with every target as it was.
Result run_and_write(const std::string& input, const Settings& settings, const Outputs& outputs,
                     const std::string& stem);

}  // namespace kerf::pipeline
