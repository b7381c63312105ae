// `kerf info FILE...`: what kerf makes of a drawing, before any planning.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/memory_option.hpp"
#include "cli/process_heap.hpp"
#include "cli/read_options.hpp"
#include "formats/readers.hpp"
#include "geometry/ring.hpp"

namespace kerf::cli {
namespace {

struct InfoArgs {
  std::vector<std::string> files;
  bool json = false;
  std::string max_memory;  // "" = the default (cli/memory_option.hpp)
  ReaderArgs reader;
};

nlohmann::json loop_json(const geometry::Loop& l, size_t id) {
  const geometry::BBox b = geometry::bounding_box(l.points);
  return {{"id", id},
          {"part", l.part},
          {"hole", l.is_hole()},
          {"length", geometry::perimeter(l.points)},
          {"area", std::abs(geometry::signed_area(l.points))},
          {"bbox", {b.xmin, b.ymin, b.xmax, b.ymax}},
          {"vertices", l.points.size()},
          {"origin", l.origin}};
}

void print_text(const formats::Drawing& d) {
  const auto& o = d.outline;
  size_t holes = 0;
  for (const auto& l : o.loops) holes += l.is_hole();
  std::printf("%s: %s, units %s\n", d.path.c_str(), d.format.c_str(), d.units.c_str());
  std::printf("  %zu loop%s, %zu part%s, %zu hole%s\n", o.loops.size(), o.loops.size() == 1 ? "" : "s",
              o.parts.size(), o.parts.size() == 1 ? "" : "s", holes, holes == 1 ? "" : "s");
  for (size_t i = 0; i < o.loops.size(); ++i) {
    const auto& l = o.loops[i];
    const geometry::BBox b = geometry::bounding_box(l.points);
    std::printf("  loop %zu: part %d %-5s length %.3f mm  area %.3f mm^2  bbox [%.3f, %.3f, %.3f, %.3f] mm  %zu vertices\n",
                i, l.part, l.is_hole() ? "hole" : "outer", geometry::perimeter(l.points),
                std::abs(geometry::signed_area(l.points)), b.xmin, b.ymin, b.xmax, b.ymax,
                l.points.size());
  }
  for (const auto& w : d.warnings) std::printf("  warning: %s\n", w.c_str());
}

ExitStatus run_info(const InfoArgs& args) {
  if (!apply_memory_option(args.max_memory, "info")) return ExitStatus::Failed;
  prepare_heap();  // after the limit: a limit that refuses the growth leaves the heap as it was
  nlohmann::json files = nlohmann::json::array();
  ExitStatus status = ExitStatus::Ok;
  for (const std::string& f : args.files) {
    try {
      const formats::Drawing d = formats::read_drawing(f, to_read_options(args.reader));
      if (args.json) {
        nlohmann::json loops = nlohmann::json::array();
        for (size_t i = 0; i < d.outline.loops.size(); ++i) loops.push_back(loop_json(d.outline.loops[i], i));
        files.push_back({{"file", d.path}, {"format", d.format}, {"units", d.units},
                         {"mm_per_unit", d.mm_per_unit}, {"loops", loops},
                         {"parts", d.outline.parts.size()}, {"warnings", d.warnings}});
      } else {
        print_text(d);
      }
    } catch (const formats::InputError& e) {
      std::cerr << "kerf info: " << e.what() << "\n";
      status = ExitStatus::Failed;
    } catch (const std::bad_alloc&) {
      std::cerr << "kerf info: " << out_of_memory(f) << "\n";
      status = ExitStatus::Failed;
    }
  }
  if (args.json) std::cout << nlohmann::json{{"files", files}}.dump(2) << "\n";
  return status;
}

}  // namespace

void add_info_command(CLI::App& app, ExitStatus& status) {
  auto [cmd, args] = make_command<InfoArgs>(app, "info", "Report the loops, parts and holes kerf reads from drawings");
  cmd->add_option("files", args->files, "Drawings: .dxf, .svg, or meshes (.stl .obj .ply .3mf ...)")
      ->required();
  cmd->add_flag("--json", args->json, "Print JSON (schema in docs/formats.md) instead of text");
  finish_command(*cmd, args, status, run_info);
}

}  // namespace kerf::cli
