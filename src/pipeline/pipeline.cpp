// read -> plan -> time -> export for one drawing (pipeline.hpp).
#include "pipeline/pipeline.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <numeric>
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

using Tasks = std::vector<std::function<void()>>;
using FileSlot = std::optional<formats::PendingFile>;

// How long a report format takes to render, longest first: a long task begun last would
// leave the other threads idle at the end.
int render_rank(exporters::ReportFormat f) {
  switch (f) {
    case exporters::ReportFormat::Pdf: return 0;  // every page, tables and insets
    case exporters::ReportFormat::Png: return 1;  // the overview, rasterised
    case exporters::ReportFormat::Svg: return 2;  // the overview
  }
  return 3;
}

// Called by a render task with each output whose bytes it has just completed (may be empty).
using Made = std::function<void(Output)>;

// The tasks that render the chosen outputs' bytes into r, the longest first. Each reads only
// the plan, the trajectory, the source and `report`, and writes only its own member of r.
Tasks render_tasks(const std::string& input, const Settings& settings, const Outputs& outputs, Result& r,
                   std::optional<exporters::ReportInput>& report, const Made& made) {
  Tasks tasks;
  const std::vector<exporters::ReportFormat> formats = outputs.reports();
  if (!formats.empty()) report = exporters::report_input(r.plan, r.trajectory, r.source);
  r.reports.resize(formats.size());
  std::vector<size_t> order(formats.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return render_rank(formats[a]) < render_rank(formats[b]); });
  // The tasks outlive this function: they hold r, `report` and the caller's arguments by
  // reference, and what is local here by value.
  for (size_t i : order)
    tasks.emplace_back([&r, &report, &made, i, format = formats[i]] {
      r.reports[i] = {format, exporters::render_report(*report, format)};
      if (made) made(output_of(format));
    });
  if (outputs.has(Output::Gcode))
    tasks.emplace_back([&r, &settings, &made] {
      r.gcode = exporters::gcode_program(r.plan, r.trajectory, settings.gcode);
      if (made) made(Output::Gcode);
    });
  // plan.json's text is made even when not written: the viewer is drawn from it.
  if (outputs.has(Output::PlanJson) || outputs.has(Output::Viewer))
    tasks.emplace_back([&r, &input, &made, json = outputs.has(Output::PlanJson), viewer = outputs.has(Output::Viewer)] {
      r.plan_json = exporters::plan_json(r.plan, r.source);
      if (made && json) made(Output::PlanJson);
      if (!viewer) return;
      const std::string where = std::filesystem::path(input).stem().string() + ".plan.json";
      r.viewer = view::render_view(view::make_view_input(view::parse_view_plan(r.plan_json, where), r.trajectory, std::nullopt));
      if (made) made(Output::Viewer);
    });
  return tasks;
}

// Makes the trajectory's file, its rows formatted as they are written: of the files, the one
// that takes CPU time.
std::function<void()> trajectory_file(const Result& r, const std::string& stem, FileSlot& slot) {
  return [&r, path = stem + ".traj.csv", &slot] {
    slot.emplace(path);
    formats::write_trajectory(*slot, r.trajectory);
    slot->finish();
  };
}

// A rendered output's file beside `stem`, and where its bytes are.
struct FileOf {
  Output output;
  std::string path;
  const std::string* bytes;
};

// The chosen outputs' files but the trajectory, in the order of kAllOutputs; r.reports must
// have its size (one per report format) and keep it.
std::vector<FileOf> files_of(const Result& r, const std::string& stem, const Outputs& outputs) {
  std::vector<FileOf> files;
  if (outputs.has(Output::Gcode)) files.push_back({Output::Gcode, stem + ".gcode", &r.gcode});
  if (outputs.has(Output::PlanJson)) files.push_back({Output::PlanJson, stem + ".plan.json", &r.plan_json});
  const std::vector<exporters::ReportFormat> formats = outputs.reports();
  for (size_t i = 0; i < formats.size(); ++i)
    files.push_back({output_of(formats[i]), stem + "." + exporters::extension(formats[i]), &r.reports[i].second});
  if (outputs.has(Output::Viewer)) files.push_back({Output::Viewer, stem + ".html", &r.viewer});
  return files;
}

// Makes one file whole under its temporary name.
void make_file(const FileOf& f, FileSlot& slot) {
  slot.emplace(f.path);
  slot->write(*f.bytes);
  slot->finish();
}

// The tasks that make the files of the rendered outputs beside `stem`, one slot each, in the
// order of files_of; `slots` is sized here and must not move while they run.
Tasks rendered_files(const Result& r, const std::string& stem, const Outputs& outputs, std::vector<FileSlot>& slots) {
  const std::vector<FileOf> files = files_of(r, stem, outputs);
  slots = std::vector<FileSlot>(files.size());
  Tasks tasks;
  for (size_t i = 0; i < files.size(); ++i) tasks.emplace_back([f = files[i], &slot = slots[i]] { make_file(f, slot); });
  return tasks;
}

// Puts every file made in place, in order, then makes the renames durable, each folder once
// (a sync per file was 40 ms of the sheet's 0.6 s). Only a failed rename (after every file is
// whole) leaves some targets new and the rest as they were.
void commit(FileSlot& trajectory, std::vector<FileSlot>& files) {
  std::vector<std::string> folders;
  auto put = [&folders](FileSlot& f) {
    if (!f) return;
    f->commit_unsynced();
    if (std::find(folders.begin(), folders.end(), f->folder()) == folders.end()) folders.push_back(f->folder());
  };
  put(trajectory);
  for (FileSlot& f : files) put(f);
  for (const std::string& folder : folders) formats::sync_folder(folder);
}

// Read, plan and time: everything before the outputs.
Result planned(const std::string& input, const Settings& settings) {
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
  return r;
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
  Result r = planned(input, settings);
  std::optional<exporters::ReportInput> report;
  run_concurrently(render_tasks(input, settings, outputs, r, report, Made{}), settings.output_threads);
  return r;
}

void write_outputs(const Result& r, const std::string& stem, const Outputs& outputs, unsigned threads) {
  FileSlot trajectory;
  std::vector<FileSlot> files;
  Tasks tasks = rendered_files(r, stem, outputs, files);
  if (outputs.has(Output::Trajectory)) tasks.insert(tasks.begin(), trajectory_file(r, stem, trajectory));
  run_concurrently(tasks, threads);
  commit(trajectory, files);
}

Result run_and_write(const std::string& input, const Settings& settings, const Outputs& outputs,
                     const std::string& stem) {
  Result r = planned(input, settings);
  r.reports.resize(outputs.reports().size());
  const std::vector<FileOf> files = files_of(r, stem, outputs);
  std::vector<FileSlot> slots(files.size());
  // Each file is made as soon as its bytes are: its write and flush overlap the renders still
  // running, where making the files after every render left the sheet's 60 ms of flushes last.
  const Made made = [&files, &slots](Output o) {
    for (size_t i = 0; i < files.size(); ++i)
      if (files[i].output == o) make_file(files[i], slots[i]);
  };
  FileSlot trajectory;
  std::optional<exporters::ReportInput> report;
  Tasks tasks = render_tasks(input, settings, outputs, r, report, made);
  // After the longest render, so that the two start together on two threads.
  if (outputs.has(Output::Trajectory))
    tasks.insert(tasks.begin() + (tasks.empty() ? 0 : 1), trajectory_file(r, stem, trajectory));
  run_concurrently(tasks, settings.output_threads);
  commit(trajectory, slots);
  return r;
}

}  // namespace kerf::pipeline
