// `kerf plan INPUT... -o OUTDIR`: the command line of the pipeline (src/pipeline): options to
// settings, inputs planned in parallel, one summary each (cli/plan_summary.hpp), the exit status.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <system_error>
#include <thread>

#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/memory_option.hpp"
#include "cli/plan_summary.hpp"
#include "cli/process_heap.hpp"
#include "cli/read_options.hpp"
#include "formats/atomic_file.hpp"
#include "formats/input_error.hpp"
#include "formats/profile.hpp"
#include "pipeline/concurrent.hpp"
#include "pipeline/pipeline.hpp"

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
  int jobs = 1;
  bool quiet = false;
  std::string max_memory;  // "" = default_memory_limit()
  ReaderArgs reader;
};

struct Outcome {
  ExitStatus status = ExitStatus::Ok;  // Ok, Incomplete or Failed
  std::string message;
};

// The command line's choices on top of the tool's and robot's settings.
pipeline::Settings settings_of(const PlanArgs& args, const formats::ToolProfile& tool,
                               const formats::RobotProfile& robot) {
  pipeline::Settings s = pipeline::settings_for(tool, robot);
  s.read = to_read_options(args.reader);
  s.planner.pilot_holes = args.pilot_holes == "auto" ? planner::PilotHoles::Auto : planner::PilotHoles::Report;
  s.planner.pilot_hole_radius = args.pilot_hole_radius;
  if (args.tooth_pitch) s.planner.tooth_pitch = *args.tooth_pitch;
  s.timing.dt = args.dt;
  // Each of the files planned at once explains its unreachable stretches and renders its
  // outputs on its share of the cores.
  s.output_threads = std::max(1u, pipeline::cores() / static_cast<unsigned>(std::min<size_t>(args.jobs, args.inputs.size())));
  s.planner.threads = s.output_threads;
  return s;
}

// Every file is made whole under a temporary name, and all are renamed into place once every
// one is complete: a failure leaves the earlier outputs as they were.
Outcome plan_one(const std::string& input, const std::string& outdir, const pipeline::Settings& settings,
                 const pipeline::Outputs& outputs) {
  namespace fs = std::filesystem;
  try {
    const std::string stem = (fs::path(outdir) / fs::path(input).stem()).string();
    const pipeline::Result result = pipeline::run_and_write(input, settings, outputs, stem);
    const bool complete = result.plan.status == planner::PlanStatus::Complete;
    return {complete ? ExitStatus::Ok : ExitStatus::Incomplete, plan_summary(input, stem, result, settings, outputs)};
  } catch (const formats::InputError& e) {
    return {ExitStatus::Failed, std::string("error: ") + e.what()};
  } catch (const formats::WriteError& e) {
    return {ExitStatus::Failed, std::string("error: ") + e.what()};
  } catch (const std::bad_alloc&) {
    return {ExitStatus::Failed, "error: " + out_of_memory(input)};
  } catch (const std::exception& e) {  // geometry::GeometryError and the rest: the input names it
    return {ExitStatus::Failed, "error: " + input + ": " + e.what()};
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

// Two inputs with one stem would write the same files: say so, or "" when all differ.
std::string stem_clash(const std::vector<std::string>& inputs) {
  std::map<std::string, std::string> stems;
  for (const std::string& in : inputs) {
    const std::string stem = std::filesystem::path(in).stem().string();
    auto [it, fresh] = stems.emplace(stem, in);
    if (!fresh) return it->second + " and " + in + " would both write " + stem + ".*: plan them into separate folders";
  }
  return "";
}

// An input that an output would overwrite: `kerf plan out/a.svg -o out` writes its report to
// out/a.svg. Returns the message, or "" when every input is safe.
std::string clobbered_input(const PlanArgs& args, const pipeline::Outputs& outputs) {
  namespace fs = std::filesystem;
  std::vector<std::string> inputs = args.inputs;
  if (!args.tool_file.empty()) inputs.push_back(args.tool_file);
  if (!args.robot_file.empty()) inputs.push_back(args.robot_file);
  for (const std::string& drawing : args.inputs)
    for (pipeline::Output o : pipeline::kAllOutputs) {
      if (!outputs.has(o)) continue;
      const fs::path out = fs::path(args.outdir) / (fs::path(drawing).stem().string() + "." + pipeline::extension(o));
      for (const std::string& in : inputs) {
        std::error_code ec;
        if (fs::equivalent(in, out, ec))
          return in + " is also an output (" + out.string() + "): choose another output folder";
      }
    }
  return "";
}

// Plans every input on `jobs` threads, with a progress line on a terminal.
std::vector<Outcome> plan_all(const PlanArgs& args, const pipeline::Settings& settings,
                              const pipeline::Outputs& outputs) {
  const size_t n = args.inputs.size();
  std::vector<Outcome> results(n);
  std::atomic<size_t> next{0}, finished{0};
  std::mutex progress;
  const bool tty = ::isatty(STDERR_FILENO) && n > 1;
  auto worker = [&] {
    for (size_t i = next++; i < n; i = next++) {
      results[i] = plan_one(args.inputs[i], args.outdir, settings, outputs);
      const size_t f = ++finished;
      if (tty) {
        std::lock_guard<std::mutex> lock(progress);
        std::fprintf(stderr, "\r[%zu/%zu] %s\033[K", f, n, args.inputs[i].c_str());
      }
    }
  };
  const size_t threads = std::min<size_t>(static_cast<size_t>(args.jobs), n);
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // no thread to be had (a process or address-space limit): fewer plan the files
    }
  }
  worker();
  for (auto& t : pool) t.join();
  if (tty) std::fprintf(stderr, "\r\033[K");
  return results;
}

ExitStatus run_plan(const PlanArgs& args) {
  pipeline::Outputs outputs;
  try {
    outputs = pipeline::parse_outputs(args.formats);
  } catch (const std::invalid_argument& e) {
    std::cerr << "kerf plan: --formats: " << e.what() << "\n";
    return ExitStatus::Usage;
  }
  formats::ToolProfile tool;
  formats::RobotProfile robot;
  try {
    tool = resolve_tool(args);
    robot = args.robot_file.empty() ? formats::default_robot_profile() : formats::read_robot_profile(args.robot_file);
  } catch (const formats::InputError& e) {
    std::cerr << "kerf plan: " << e.what() << "\n";
    return ExitStatus::Failed;
  }
  if (const std::string clash = stem_clash(args.inputs); !clash.empty()) {
    std::cerr << "kerf plan: " << clash << "\n";
    return ExitStatus::Usage;
  }
  if (const std::string clash = clobbered_input(args, outputs); !clash.empty()) {
    std::cerr << "kerf plan: " << clash << "\n";
    return ExitStatus::Usage;
  }
  if (!apply_memory_option(args.max_memory, "plan")) return ExitStatus::Failed;
  prepare_heap();
  std::error_code ec;
  std::filesystem::create_directories(args.outdir, ec);
  if (ec) {
    std::cerr << "kerf plan: cannot create " << args.outdir << ": " << ec.message() << "\n";
    return ExitStatus::Failed;
  }
  if (!args.quiet)
    std::cout << "tool " << tool.name << ": Rmin " << tool.rmin << " mm, feed " << tool.feed << " mm/s, kerf "
              << tool.kerf << " mm" << (args.tool_file.empty() ? " (built-in default profile)" : "") << "; robot "
              << robot.name << (args.robot_file.empty() ? " (built-in default)" : "") << "\n";
  ExitStatus worst = ExitStatus::Ok;
  for (const Outcome& r : plan_all(args, settings_of(args, tool, robot), outputs)) {
    if (r.status == ExitStatus::Failed) std::cerr << "kerf plan: " << r.message << "\n";
    else if (!args.quiet || r.status != ExitStatus::Ok) std::cout << r.message << "\n";
    worst = worse(worst, r.status);
  }
  return worst;
}

}  // namespace

void add_plan_command(CLI::App& app, ExitStatus& status) {
  auto [cmd, args] = make_command<PlanArgs>(app, "plan", "Plan cuts: drawings to trajectories and plan summaries");
  cmd->add_option("inputs", args->inputs, "Drawings: .dxf, .svg, or meshes")->required();
  cmd->add_option("-o,--output", args->outdir, "Output folder (created if missing)")->capture_default_str();
  // Missing files and folders are the profile reader's errors (status 1, tests/bad/profile/).
  cmd->add_option("--tool", args->tool_file, "Tool profile (TOML); default: the paper's robot");
  cmd->add_option("--robot", args->robot_file, "Robot profile (TOML); default: the paper's iRobot Create");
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
  finish_command(*cmd, args, status, run_plan);
}

}  // namespace kerf::cli
