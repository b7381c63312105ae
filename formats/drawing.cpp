#include "formats/drawing.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace kerf::formats {

std::optional<double> mm_per_named_unit(const std::string& unit) {
  std::string u = unit;
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::tolower(c); });
  if (u == "mm") return 1.0;
  if (u == "cm") return 10.0;
  if (u == "m") return 1000.0;
  if (u == "in" || u == "inch") return 25.4;
  if (u == "ft") return 304.8;
  if (u == "pt") return 25.4 / 72.0;
  if (u == "pc") return 25.4 / 6.0;
  if (u == "px") return 25.4 / 96.0;
  return std::nullopt;
}

namespace {

std::string end_text(const geometry::OpenEnd& e) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << e.at.x << ", " << e.at.y << ") mm [" << e.origin << "]";
  return s.str();
}

}  // namespace

std::string skipped_chain_warning(const geometry::OpenChain& chain) {
  return "skipped open chain from " + end_text(chain.front) + " to " + end_text(chain.back);
}

geometry::Outline finish_outline(const std::string& file, std::vector<geometry::Piece> pieces,
                                 const ReadOptions& options, std::vector<std::string>& warnings) {
  geometry::Chains chains = geometry::chain_pieces_keep_open(std::move(pieces), options.tol.join);
  if (!chains.open.empty()) {
    if (options.open_chains == OpenChains::Error)
      throw InputError(file, "", geometry::open_chain_error(chains.open).what());
    for (const geometry::OpenChain& c : chains.open) warnings.push_back(skipped_chain_warning(c));
  }
  return finish_loops(file, std::move(chains.loops), options, warnings);
}

geometry::Outline finish_loops(const std::string& file, std::vector<geometry::SourceLoop> loops,
                               const ReadOptions& options, std::vector<std::string>& warnings) {
  if (loops.empty()) throw InputError(file, "", "the drawing has no closed outline to cut");
  try {
    geometry::Resolution r = geometry::resolve_loops(std::move(loops), options.loops, options.tol);
    // Loops whose filled region is empty (a polygon through collinear points) would
    // otherwise give a "complete" plan of nothing.
    if (r.loops.empty()) throw InputError(file, "", "the drawing's loops enclose no area: nothing to cut");
    warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
    return geometry::build_outline(std::move(r.loops), options.tol,
                                   r.loops_meet ? geometry::CrossingCheck::Run : geometry::CrossingCheck::KnownNone);
  } catch (const geometry::GeometryError& e) {
    throw InputError(file, "", e.what());
  }
}

}  // namespace kerf::formats
