#include "formats/dxf/units.hpp"

#include <numbers>

namespace kerf::formats::dxf {
namespace {

struct UnitCode {
  int code;
  const char* name;
  double mm;
};
// $INSUNITS codes with an exact definition (the US survey units are 1200/3937 m per ft).
constexpr UnitCode kUnitCodes[] = {
    {1, "in", 25.4}, {2, "ft", 304.8}, {3, "mi", 1609344.0}, {4, "mm", 1.0}, {5, "cm", 10.0},
    {6, "m", 1000.0}, {7, "km", 1e6}, {8, "microinch", 25.4e-6}, {9, "mil", 0.0254},
    {10, "yd", 914.4}, {11, "angstrom", 1e-7}, {12, "nm", 1e-6}, {13, "um", 1e-3},
    {14, "dm", 100.0}, {15, "dam", 1e4}, {16, "hm", 1e5}, {17, "Gm", 1e12},
    {18, "au", 149597870700e3}, {19, "ly", 9460730472580800e3},
    {20, "pc", 149597870700e3 * 648000 / std::numbers::pi},
    {21, "US survey ft", 1200.0 / 3937.0 * 1000.0},
    {22, "US survey in", 100.0 / 3937.0 * 1000.0}, {23, "US survey yd", 3600.0 / 3937.0 * 1000.0},
    {24, "US survey mi", 6336000.0 / 3937.0 * 1000.0}};

}  // namespace

double resolve_units(const std::string& path, const ReadOptions& options,
                     std::optional<int> insunits, Drawing& drawing) {
  if (insunits && *insunits != 0) {
    for (const UnitCode& u : kUnitCodes) {
      if (u.code != *insunits) continue;
      drawing.units = std::string(u.name) + " ($INSUNITS " + std::to_string(u.code) + ")";
      if (options.units)
        drawing.warnings.push_back("the unit option '" + *options.units + "' is ignored: the drawing is in " +
                                   drawing.units);
      return u.mm;
    }
  }
  const std::string what = !insunits        ? "no $INSUNITS"
                           : *insunits == 0 ? "$INSUNITS 0, unitless"
                                            : "unknown $INSUNITS " + std::to_string(*insunits);
  if (options.units) {
    const auto mm = mm_per_named_unit(*options.units);
    if (!mm) throw InputError(path, "", "unknown unit '" + *options.units + "' (use mm, cm, m, in or ft)");
    drawing.units = *options.units + " (from the options; " + what + ")";
    drawing.warnings.push_back("the drawing has " + what + ": using " + *options.units +
                               " from the options");
    return *mm;
  }
  drawing.units = "mm (assumed: " + what + ")";
  drawing.warnings.push_back("the drawing has " + what + ": assumed mm");
  return 1.0;
}

}  // namespace kerf::formats::dxf
