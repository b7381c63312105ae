// read -> plan -> time -> export for one drawing (pipeline.hpp).
#include "pipeline/pipeline.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "formats/atomic_file.hpp"
#include "formats/digest.hpp"
#include "formats/readers.hpp"
#include "pipeline/concurrent.hpp"
#include "planner/section_planner.hpp"
#include "view/view.hpp"

namespace kerf::pipeline {
namespace {

exporters::ReportFormat report_format(Output o) {
  switch (o) {
    case Output::Svg: return exporters::ReportFormat::Svg;
    case Output::Pdf: return exporters::ReportFormat::Pdf;
    default: return exporters::ReportFormat::Png;
  }
}

Output output_of(exporters::ReportFormat f) {
  switch (f) {
    case exporters::ReportFormat::Svg: return Output::Svg;
    case exporters::ReportFormat::Pdf: return Output::Pdf;
    case exporters::ReportFormat::Png: return Output::Png;
  }
  return Output::Png;
}

bool is_report(Output o) { return o == Output::Svg || o == Output::Pdf || o == Output::Png; }

exporters::PlanSource plan_source(const std::string& input, const Result& r, const Settings& s) {
  exporters::PlanSource src;
  src.file = input;
  src.sha256 = r.trajectory.meta.source_sha256.value_or("");
  src.units = r.drawing.units;
  src.tool = s.tool_name;
  src.feed = s.timing.feed;
  src.duration = timing::duration(r.trajectory);
  src.chord_tol = s.read.tol.chord;
  return src;
}

// Renders the chosen outputs' bytes into r, each on its own task: they read only the plan,
// the trajectory and the source, and each writes only its own member of r.
void render_outputs(const std::string& input, const Settings& settings, const Outputs& outputs, Result& r) {
  namespace fs = std::filesystem;
  std::vector<std::function<void()>> tasks;
  // The reports first: the PDF is most often the longest, and a long task begun last would
  // leave the other threads idle at the end.
  const std::vector<exporters::ReportFormat> formats = outputs.reports();
  std::optional<exporters::ReportInput> report;
  if (!formats.empty()) report = exporters::report_input(r.plan, r.trajectory, r.source);
  r.reports.resize(formats.size());
  for (size_t i = 0; i < formats.size(); ++i)
    tasks.emplace_back([&, i] { r.reports[i] = {formats[i], exporters::render_report(*report, formats[i])}; });
  if (outputs.has(Output::Gcode))
    tasks.emplace_back([&] { r.gcode = exporters::gcode_program(r.plan, r.trajectory, settings.gcode); });
  // plan.json's text is made even when not written: the viewer is drawn from it.
  if (outputs.has(Output::PlanJson) || outputs.has(Output::Viewer))
    tasks.emplace_back([&] {
      r.plan_json = exporters::plan_json(r.plan, r.source);
      if (!outputs.has(Output::Viewer)) return;
      const std::string where = fs::path(input).stem().string() + ".plan.json";
      r.viewer = view::render_view(view::make_view_input(view::parse_view_plan(r.plan_json, where), r.trajectory, std::nullopt));
    });
  run_concurrently(tasks, settings.output_threads);
}

}  // namespace

const char* extension(Output o) {
  switch (o) {
    case Output::Trajectory: return "traj.csv";
    case Output::Gcode: return "gcode";
    case Output::PlanJson: return "plan.json";
    case Output::Svg: return "svg";
    case Output::Pdf: return "pdf";
    case Output::Png: return "png";
    case Output::Viewer: return "html";
  }
  return "?";
}

std::vector<exporters::ReportFormat> Outputs::reports() const {
  std::vector<exporters::ReportFormat> out;
  for (Output o : kAllOutputs)
    if (has(o) && is_report(o)) out.push_back(report_format(o));
  return out;
}

Outputs parse_outputs(const std::string& list) {
  Outputs out;
  std::string reports;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (item == "traj") out.add(Output::Trajectory);
    else if (item == "gcode") out.add(Output::Gcode);
    else if (item == "json") out.add(Output::PlanJson);
    else if (item == "html") out.add(Output::Viewer);
    else reports += (reports.empty() ? "" : ",") + item;
  }
  if (!reports.empty())
    for (exporters::ReportFormat f : exporters::parse_report_formats(reports)) out.add(output_of(f));
  return out;
}

Settings settings_for(const formats::ToolProfile& tool, const formats::RobotProfile& robot) {
  Settings s;
  s.planner.rmin = tool.rmin;
  s.planner.kerf = tool.kerf;
  s.planner.blade_can_lift = tool.can_lift;
  s.timing = timing::timing_config(tool, robot);
  s.gcode.drills = tool.drills;
  s.gcode.can_lift = tool.can_lift;
  s.gcode.tool = tool.name;
  s.gcode.robot = robot.name;
  s.tool_name = tool.name;
  s.robot_name = robot.name;
  return s;
}

Result run(const std::string& input, const Settings& settings, const Outputs& outputs) {
  namespace fs = std::filesystem;
  Result r;
  r.drawing = formats::read_drawing(input, settings.read);
  r.plan = planner::SectionPlanner(settings.planner).solve(r.drawing.outline);

  formats::TrajectoryMeta meta;
  meta.source = fs::path(input).filename().string();
  meta.source_sha256 = formats::sha256_of_file(input);
  meta.kerf_version = settings.kerf_version;
  meta.tool = settings.tool_name;
  meta.robot = settings.robot_name;
  r.trajectory = timing::time_plan(r.plan, settings.timing, meta);
  r.source = plan_source(input, r, settings);
  render_outputs(input, settings, outputs, r);
  return r;
}

void write_outputs(const Result& r, const std::string& stem, const Outputs& outputs, unsigned threads) {
  std::vector<std::function<void()>> writes;
  // The trajectory first: formatting its rows is the one write that takes CPU time.
  if (outputs.has(Output::Trajectory))
    writes.emplace_back([&] { formats::write_trajectory(stem + ".traj.csv", r.trajectory); });
  auto write = [&](std::string path, const std::string& bytes) {
    writes.emplace_back([path = std::move(path), &bytes] { formats::write_file_atomically(path, bytes); });
  };
  if (outputs.has(Output::Gcode)) write(stem + ".gcode", r.gcode);
  if (outputs.has(Output::PlanJson)) write(stem + ".plan.json", r.plan_json);
  for (const auto& [format, bytes] : r.reports) write(stem + "." + exporters::extension(format), bytes);
  if (outputs.has(Output::Viewer)) write(stem + ".html", r.viewer);
  run_concurrently(writes, threads);
}

}  // namespace kerf::pipeline
