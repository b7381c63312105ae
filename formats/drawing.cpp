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

geometry::Outline finish_outline(const std::string& file, std::vector<geometry::Piece> pieces,
                                 const geometry::Tolerances& tol) {
  std::vector<geometry::SourceLoop> loops;
  try {
    loops = geometry::chain_pieces(std::move(pieces), tol.join);
  } catch (const geometry::OpenChainError& e) {
    throw InputError(file, "", e.what());
  }
  if (loops.empty()) throw InputError(file, "", "the drawing has no closed outline to cut");
  try {
    return geometry::build_outline(std::move(loops), tol);
  } catch (const geometry::GeometryError& e) {
    throw InputError(file, "", e.what());
  }
}

}  // namespace kerf::formats
