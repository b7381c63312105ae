// Reader options shared by every command that reads drawings (info, plan, check).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "formats/drawing.hpp"

namespace kerf::cli {

struct ReaderArgs {
  double chord_tol = 0.01;
  double join_tol = 0.01;
  std::vector<std::string> layers;
  std::optional<double> slice_z;
  std::string mesh_outline = "section";
  std::optional<std::string> units;
  std::string open_chains = "error";
  std::string loops = "region";
};

void add_reader_options(CLI::App& cmd, ReaderArgs& args);
formats::ReadOptions to_read_options(const ReaderArgs& args);

}  // namespace kerf::cli
