// Drawing units of a DXF: the header's $INSUNITS, or the unit option for unitless drawings,
// or mm. It does NOT scale anything itself (the builder maps drawing units to mm with the
// factor returned). Private to the DXF reader.
#pragma once

#include <optional>
#include <string>

#include "formats/drawing.hpp"

namespace kerf::formats::dxf {

// Sets drawing.units (and a warning for what was assumed or ignored) and returns mm per drawing
// unit. Throws InputError for an unknown unit option when the drawing needs it.
double resolve_units(const std::string& path, const ReadOptions& options,
                     std::optional<int> insunits, Drawing& drawing);

}  // namespace kerf::formats::dxf
