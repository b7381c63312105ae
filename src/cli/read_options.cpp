#include "cli/read_options.hpp"

namespace kerf::cli {

void add_reader_options(CLI::App& cmd, ReaderArgs& args) {
  cmd.add_option("--chord-tol", args.chord_tol, "Largest chord error when flattening curves, mm")
      ->capture_default_str()->check(CLI::PositiveNumber)->group("Reading");
  cmd.add_option("--join-tol", args.join_tol, "Ends closer than this join into loops, mm")
      ->capture_default_str()->check(CLI::PositiveNumber)->group("Reading");
  cmd.add_option("--layer", args.layers, "DXF: read only these layers (repeatable)")->group("Reading");
  cmd.add_option("--slice-z", args.slice_z, "Meshes: cross-section height z, mm (default: middle)")
      ->group("Reading");
  cmd.add_option("--mesh-outline", args.mesh_outline, "Meshes: section or silhouette")
      ->check(CLI::IsMember({"section", "silhouette"}))->capture_default_str()->group("Reading");
  cmd.add_option("--units", args.units, "Unit of unitless inputs: mm, cm, m, in, ft")
      ->check(CLI::IsMember({"mm", "cm", "m", "in", "ft"}))->group("Reading");
  cmd.add_option("--open-chains", args.open_chains,
                 "Chains that do not close: error (refuse the drawing) or skip (warn, use the closed loops)")
      ->check(CLI::IsMember({"error", "skip"}))->capture_default_str()->group("Reading");
  cmd.add_option("--loops", args.loops,
                 "region: the filled region the drawing shows (crossing loops united, SVG fill-rule); "
                 "as-drawn: refuse loops that cross or touch")
      ->check(CLI::IsMember({"region", "as-drawn"}))->capture_default_str()->group("Reading");
}

formats::ReadOptions to_read_options(const ReaderArgs& args) {
  formats::ReadOptions o;
  o.tol.chord = args.chord_tol;
  o.tol.join = args.join_tol;
  o.layers = args.layers;
  o.slice_z = args.slice_z;
  o.mesh_outline = args.mesh_outline == "silhouette" ? formats::MeshOutline::Silhouette
                                                     : formats::MeshOutline::Section;
  o.units = args.units;
  o.open_chains = args.open_chains == "skip" ? formats::OpenChains::Skip : formats::OpenChains::Error;
  o.loops = args.loops == "as-drawn" ? geometry::LoopMode::AsDrawn : geometry::LoopMode::Region;
  return o;
}

}  // namespace kerf::cli
