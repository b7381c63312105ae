// `kerf report S.plan.json... [-o DIR] [--formats svg,pdf,png]`: draws the plan report again
// from saved files (plan.json and the traj.csv beside it), without planning.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/memory_option.hpp"
#include "exporters/report.hpp"
#include "formats/readers.hpp"

namespace kerf::cli {
namespace {

struct ReportArgs {
  std::vector<std::string> plans;
  std::string outdir;  // empty: beside each plan.json
  std::string formats = "svg,pdf,png";
  std::string max_memory;  // "" = the default (cli/memory_option.hpp)
};

std::string stem_of(const std::string& plan_path) {
  std::string name = std::filesystem::path(plan_path).filename().string();
  for (const std::string suffix : {".plan.json", ".json"})
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return name.substr(0, name.size() - suffix.size());
  return name;
}

// Old plan summaries carry no loop geometry: take it from the drawing they name.
void loops_from_drawing(exporters::ReportInput& in, const std::string& plan_path) {
  namespace fs = std::filesystem;
  const std::string& src = in.summary.source_file;
  if (src.empty()) return;
  fs::path drawing = src;
  if (!fs::exists(drawing)) drawing = fs::path(plan_path).parent_path() / fs::path(src).filename();
  if (!fs::exists(drawing)) return;
  const formats::Drawing d = formats::read_drawing(drawing.string(), formats::ReadOptions{});
  if (d.outline.loops.size() != in.loops.size() && !in.loops.empty()) return;
  in.loops.clear();
  for (const auto& l : d.outline.loops) in.loops.push_back({l.points, l.part, l.is_hole()});
  in.summary.warnings.push_back("loops re-read from " + drawing.string() +
                                (in.summary.kerf > 0.0 ? " (without the kerf offset)" : ""));
}

// One plan's report, written whole or not at all (exporters write under temporary names).
ExitStatus report_one(const std::string& plan, const ReportArgs& args,
                      const std::vector<exporters::ReportFormat>& formats) {
  return run_reporting_errors("report", plan, [&] {
    exporters::ReportInput in = exporters::read_report_input(plan);
    if (in.loops.empty()) loops_from_drawing(in, plan);
    const std::filesystem::path dir =
        args.outdir.empty() ? std::filesystem::path(plan).parent_path() : std::filesystem::path(args.outdir);
    const std::string stem = (dir / stem_of(plan)).string();
    exporters::write_reports(in, stem, formats);
    std::cout << plan << " -> " << stem << ".{";
    for (size_t i = 0; i < formats.size(); ++i) std::cout << (i ? "," : "") << exporters::extension(formats[i]);
    std::cout << "}\n";
    return ExitStatus::Ok;
  });
}

ExitStatus run_report(const ReportArgs& args) {
  std::vector<exporters::ReportFormat> formats;
  try {
    formats = exporters::parse_report_formats(args.formats);
  } catch (const std::invalid_argument& e) {
    std::cerr << "kerf report: " << e.what() << "\n";
    return ExitStatus::Usage;
  }
  if (!apply_memory_option(args.max_memory, "report")) return ExitStatus::Failed;
  if (!args.outdir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.outdir, ec);
    if (ec) {
      std::cerr << "kerf report: cannot create " << args.outdir << ": " << ec.message() << "\n";
      return ExitStatus::Failed;
    }
  }
  ExitStatus worst = ExitStatus::Ok;
  for (const std::string& plan : args.plans) worst = worse(worst, report_one(plan, args, formats));
  return worst;
}

}  // namespace

void add_report_command(CLI::App& app, ExitStatus& status) {
  auto [cmd, args] =
      make_command<ReportArgs>(app, "report", "Draw the plan report (SVG, PDF, PNG) from saved plan files");
  add_input_files(*cmd, "plans", args->plans, "Plan summaries S.plan.json (S.traj.csv is read from beside each)");
  cmd->add_option("-o,--output", args->outdir, "Output folder (default: beside each plan)");
  cmd->add_option("--formats", args->formats, "Comma-separated: svg, pdf, png")->capture_default_str();
  finish_command(*cmd, args, status, run_report);
}

}  // namespace kerf::cli
