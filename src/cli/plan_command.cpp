// `kerf plan INPUT... -o OUTDIR`: drawings to cut programs (docs/design.md, Contracts).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli/commands.hpp"
#include "cli/read_options.hpp"
#include "exporters/gcode.hpp"
#include "exporters/plan_json.hpp"
#include "exporters/report.hpp"
#include "formats/atomic_file.hpp"
#include "formats/digest.hpp"
#include "formats/profile.hpp"
#include "formats/readers.hpp"
#include "formats/trajectory.hpp"
#include "view/view.hpp"
#include "planner/section_planner.hpp"
#include "timing/timing.hpp"

namespace kerf::cli {
namespace {

struct PlanArgs {
  std::vector<std::string> inputs;
  std::string outdir = "out";
  std::string tool_file;
  std::string robot_file;
  std::optional<double> rmin, blade_depth, blade_angle, feed, kerf;
  std::string pilot_holes = "report";
  double pilot_hole_radius = 5.0;
  std::optional<double> tooth_pitch;
  double dt = 0.05;
  std::string formats = "traj,gcode,json,svg,pdf";
  std::vector<exporters::ReportFormat> reports;  // parsed from `formats`
  bool traj = true, gcode = true, json = true, html = false;
  int jobs = 1;
  bool quiet = false;
  ReaderArgs reader;
};

struct Outcome {
  int status = 0;  // 0 complete, 3 incomplete, 1 error
  std::string message;
};

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

Outcome plan_one(const std::string& input, const PlanArgs& args, const formats::ToolProfile& tool,
                 const formats::RobotProfile& robot) {
  namespace fs = std::filesystem;
  try {
    const formats::Drawing drawing = formats::read_drawing(input, to_read_options(args.reader));
    planner::PlannerConfig cfg;
    cfg.rmin = tool.rmin;
    cfg.kerf = tool.kerf;
    cfg.blade_can_lift = tool.can_lift;
    cfg.pilot_holes = args.pilot_holes == "auto" ? planner::PilotHoles::Auto : planner::PilotHoles::Report;
    cfg.pilot_hole_radius = args.pilot_hole_radius;
    if (args.tooth_pitch) cfg.tooth_pitch = *args.tooth_pitch;
    const planner::Plan plan = planner::SectionPlanner(cfg).solve(drawing.outline);

    formats::TrajectoryMeta meta;
    meta.source = fs::path(input).filename().string();
    meta.source_sha256 = formats::sha256_of_file(input);
    meta.kerf_version = KERF_VERSION;
    meta.tool = tool.name;
    meta.robot = robot.name;
    timing::TimingConfig tcfg = timing::timing_config(tool, robot);
    tcfg.dt = args.dt;
    const formats::Trajectory traj = timing::time_plan(plan, tcfg, meta);

    exporters::PlanSource src;
    src.file = input;
    src.sha256 = *meta.source_sha256;
    src.units = drawing.units;
    src.tool = tool.name;
    src.feed = tool.feed;
    src.duration = timing::duration(traj);
    src.chord_tol = args.reader.chord_tol;
    const std::string json = exporters::plan_json(plan, src);
    std::string gcode;
    if (args.gcode) {
      exporters::GcodeOptions gopt;
      gopt.drills = tool.drills;
      gopt.can_lift = tool.can_lift;
      gopt.tool = tool.name;
      gopt.robot = robot.name;
      gcode = exporters::gcode_program(plan, traj, gopt);
    }

    const std::string stem = (fs::path(args.outdir) / fs::path(input).stem()).string();
    std::string html;  // the viewer, from the same plan.json text the file gets
    if (args.html) html = view::render_view(view::make_view_input(view::parse_view_plan(json, stem + ".plan.json"), traj, std::nullopt));
    // Everything is computed before the first file is written; each file is written whole
    // under a temporary name and renamed.
    if (args.traj) formats::write_trajectory(stem + ".traj.csv", traj);
    if (args.gcode) formats::write_file_atomically(stem + ".gcode", gcode);
    if (args.json) formats::write_file_atomically(stem + ".plan.json", json);
    if (!args.reports.empty()) exporters::write_reports(exporters::report_input(plan, traj, src), stem, args.reports);
    if (args.html) formats::write_file_atomically(stem + ".html", html);
    std::string written;
    for (const char* part : {"traj.csv", "gcode", "plan.json", "svg", "pdf", "png", "html"}) {
      const std::string p(part);
      const bool on = (p == "traj.csv" && args.traj) || (p == "gcode" && args.gcode) ||
                      (p == "plan.json" && args.json) || (p == "html" && args.html) ||
                      std::any_of(args.reports.begin(), args.reports.end(),
                                  [&](exporters::ReportFormat f) { return p == exporters::extension(f); });
      if (on) written += (written.empty() ? "" : ",") + p;
    }

    int counts[4] = {0, 0, 0, 0};
    for (const auto& s : plan.sections) ++counts[static_cast<int>(s.type)];
    std::ostringstream m;
    m << input << ": " << (plan.status == planner::PlanStatus::Complete ? "complete" : "INCOMPLETE") << ", "
      << plan.sections.size() << " sections (O " << counts[0] << ", C " << counts[1] << ", I " << counts[2]
      << ", S " << counts[3] << "), cut " << fmt("%.3f", plan.cutting_length() / 1000) << " m, reversed "
      << fmt("%.3f", plan.reversing_length() / 1000) << " m, links " << fmt("%.3f", plan.link_length() / 1000)
      << " m, total " << fmt("%.3f", plan.total_length() / 1000) << " m, " << fmt("%.1f", src.duration)
      << " s at " << fmt("%.1f", tool.feed) << " mm/s -> " << stem << ".{" << written << "}";
    // The first few stretches here; every one, with its points and remedy, in S.plan.json.
    constexpr size_t kShown = 5;
    double unreachable_mm = 0;
    for (const auto& u : plan.unreachable) unreachable_mm += u.length;
    if (!plan.unreachable.empty())
      m << "\n  " << plan.unreachable.size() << " unreachable stretch" << (plan.unreachable.size() == 1 ? "" : "es")
        << ", " << fmt("%.1f", unreachable_mm) << " mm in all";
    for (size_t ui = 0; ui < std::min(kShown, plan.unreachable.size()); ++ui) {
      const auto& u = plan.unreachable[ui];
      m << "\n  unreachable: loop " << u.loop << " s " << fmt("%.1f", u.s0) << ".." << fmt("%.1f", u.s1)
        << " mm (" << fmt("%.1f", u.length) << " mm) near (" << fmt("%.1f", u.points.front().x) << ", "
        << fmt("%.1f", u.points.front().y) << "): " << u.reason;
      if (u.pilot_hole) m << "; pilot hole at (" << fmt("%.1f", u.pilot_hole->x) << ", " << fmt("%.1f", u.pilot_hole->y) << ")";
    }
    if (plan.unreachable.size() > kShown)
      m << "\n  ... and " << plan.unreachable.size() - kShown << " more in " << stem << ".plan.json";
    const auto drilled = std::count_if(plan.pilot_holes.begin(), plan.pilot_holes.end(),
                                       [](const planner::PilotHole& h) { return h.used; });
    if (drilled > 0)
      m << "\n  " << drilled << " pilot hole" << (drilled == 1 ? "" : "s") << " drilled (radius "
        << fmt("%.1f", plan.config.pilot_hole_radius) << " mm), listed in " << stem << ".plan.json";
    if (args.pilot_holes == "auto" && !plan.unreachable.empty())
      m << "\n  warning: no pilot hole cuts what is left: it bends round the waste tighter than Rmin "
           "(a smaller Rmin or a drill can)";
    for (const auto& w : drawing.warnings) m << "\n  warning: " << w;
    for (const auto& w : plan.warnings) m << "\n  warning: " << w;
    return {plan.status == planner::PlanStatus::Complete ? 0 : 3, m.str()};
  } catch (const formats::InputError& e) {
    return {1, std::string("error: ") + e.what()};
  } catch (const formats::WriteError& e) {
    return {1, std::string("error: ") + e.what()};
  } catch (const geometry::GeometryError& e) {
    return {1, "error: " + input + ": " + e.what()};
  } catch (const std::exception& e) {
    return {1, "error: " + input + ": " + e.what()};
  }
}

formats::ToolProfile resolve_tool(const PlanArgs& args) {
  formats::ToolProfile tool = args.tool_file.empty() ? formats::default_tool_profile()
                                                     : formats::read_tool_profile(args.tool_file);
  if (args.blade_depth || args.blade_angle) {
    if (!args.blade_depth || !args.blade_angle)
      throw CLI::ValidationError("--blade-depth and --blade-angle go together");
    tool.rmin = formats::rmin_from_blade(*args.blade_depth, *args.blade_angle);
  }
  if (args.rmin) tool.rmin = *args.rmin;
  if (args.feed) tool.feed = *args.feed;
  if (args.kerf) tool.kerf = *args.kerf;
  return tool;
}

}  // namespace

void add_plan_command(CLI::App& app, int& status) {
  auto args = std::make_shared<PlanArgs>();
  auto* cmd = app.add_subcommand("plan", "Plan cuts: drawings to trajectories and plan summaries");
  cmd->add_option("inputs", args->inputs, "Drawings: .dxf, .svg, or meshes")->required();
  cmd->add_option("-o,--output", args->outdir, "Output folder (created if missing)")->capture_default_str();
  cmd->add_option("--tool", args->tool_file, "Tool profile (TOML); default: the paper's robot")
      ->check(CLI::ExistingFile);
  cmd->add_option("--robot", args->robot_file, "Robot profile (TOML); default: the paper's iRobot Create")
      ->check(CLI::ExistingFile);
  cmd->add_option("--rmin", args->rmin, "Minimum turning radius of the blade, mm")->check(CLI::PositiveNumber);
  cmd->add_option("--blade-depth", args->blade_depth, "Blade depth l, mm (Rmin = l / tan(angle))")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--blade-angle", args->blade_angle, "Largest blade angle, degrees")->check(CLI::Range(0.001, 89.999));
  cmd->add_option("--feed", args->feed, "Feed while cutting, mm/s")->check(CLI::PositiveNumber);
  cmd->add_option("--kerf", args->kerf, "Kerf width, mm: the path runs kerf/2 into waste")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--pilot-holes", args->pilot_holes,
                  "report: propose pilot holes; auto: drill them and cut what the plan leaves from there")
      ->check(CLI::IsMember({"report", "auto"}))->capture_default_str();
  cmd->add_option("--pilot-hole-radius", args->pilot_hole_radius,
                  "Radius of a drilled pilot hole, mm: its centre keeps this far from the part")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--formats", args->formats,
                 "Outputs, comma-separated: traj (S.traj.csv), gcode (S.gcode), json (S.plan.json), svg, pdf, png (report), html (S.html, the viewer)")
      ->capture_default_str();
  cmd->add_option("--tooth-pitch", args->tooth_pitch,
                 "Saw-tooth pitch of S sections, mm (default: the sample step, Rmin/50; 0: branch until "
                 "every reachable point is cut, at a cost in travel)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--dt", args->dt, "Trajectory sample interval, s")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("-j,--jobs", args->jobs, "Plan this many files in parallel")->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "Print only errors and incomplete plans");
  add_reader_options(*cmd, args->reader);
  cmd->callback([args, &status] {
    formats::ToolProfile tool;
    try {
      std::string reports;
      args->traj = args->gcode = args->json = args->html = false;
      std::stringstream list(args->formats);
      for (std::string item; std::getline(list, item, ',');) {
        if (item == "traj") args->traj = true;
        else if (item == "gcode") args->gcode = true;
        else if (item == "json") args->json = true;
        else if (item == "html") args->html = true;
        else reports += (reports.empty() ? "" : ",") + item;
      }
      args->reports = reports.empty() ? std::vector<exporters::ReportFormat>{}
                                      : exporters::parse_report_formats(reports);
    } catch (const std::invalid_argument& e) {
      std::cerr << "kerf plan: --formats: " << e.what() << "\n";
      status = 2;
      return;
    }
    formats::RobotProfile robot;
    try {
      tool = resolve_tool(*args);
      robot = args->robot_file.empty() ? formats::default_robot_profile()
                                       : formats::read_robot_profile(args->robot_file);
    } catch (const formats::InputError& e) {
      std::cerr << "kerf plan: " << e.what() << "\n";
      status = 1;
      return;
    }
    // Two inputs with one stem would write the same files.
    std::map<std::string, std::string> stems;
    for (const std::string& in : args->inputs) {
      const std::string stem = std::filesystem::path(in).stem().string();
      auto [it, fresh] = stems.emplace(stem, in);
      if (!fresh) {
        std::cerr << "kerf plan: " << it->second << " and " << in << " would both write " << stem
                  << ".*: plan them into separate folders\n";
        status = 2;
        return;
      }
    }
    std::error_code ec;
    std::filesystem::create_directories(args->outdir, ec);
    if (ec) {
      std::cerr << "kerf plan: cannot create " << args->outdir << ": " << ec.message() << "\n";
      status = 1;
      return;
    }
    if (!args->quiet)
      std::cout << "tool " << tool.name << ": Rmin " << tool.rmin << " mm, feed " << tool.feed << " mm/s, kerf "
                << tool.kerf << " mm" << (args->tool_file.empty() ? " (built-in default profile)" : "") << "; robot "
                << robot.name << (args->robot_file.empty() ? " (built-in default)" : "") << "\n";
    const size_t n = args->inputs.size();
    std::vector<Outcome> results(n);
    std::atomic<size_t> next{0}, finished{0};
    std::mutex progress;
    const bool tty = ::isatty(STDERR_FILENO) && n > 1;
    auto worker = [&] {
      for (size_t i = next++; i < n; i = next++) {
        results[i] = plan_one(args->inputs[i], *args, tool, robot);
        const size_t f = ++finished;
        if (tty) {
          std::lock_guard<std::mutex> lock(progress);
          std::fprintf(stderr, "\r[%zu/%zu] %s\033[K", f, n, args->inputs[i].c_str());
        }
      }
    };
    const size_t threads = std::min<size_t>(static_cast<size_t>(args->jobs), n);
    std::vector<std::thread> pool;
    for (size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (tty) std::fprintf(stderr, "\r\033[K");
    int worst = 0;
    for (const Outcome& r : results) {
      if (r.status == 1) std::cerr << "kerf plan: " << r.message << "\n";
      else if (!args->quiet || r.status != 0) std::cout << r.message << "\n";
      if (r.status == 1) worst = 1;
      else if (r.status == 3 && worst == 0) worst = 3;
    }
    status = worst;
  });
}

}  // namespace kerf::cli
