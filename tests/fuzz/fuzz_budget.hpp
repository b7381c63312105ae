// The points budget of the drawing readers' fuzz targets (fuzz_dxf, fuzz_svg), below kerf's 1.5
// million (geometry/point_budget.hpp), as -max_len bounds the input: the fuzzer is here for the
// readers' logic, not for the region's cost at scale, which the bench measures (tests/bench,
// docs/performance.md). A few KB of mangled curves can flatten to 10^5 crossing vertices, and
// CGAL's arrangement of them takes 12 to 27 s of CPU in the sanitized build (0.4 to 1.6 s in
// Release), over the 10 s that scripts/fuzz calls a hang:
// - fuzz_svg's campaigns of 2026-12-23 stopped on six such inputs of mangled cubics;
// - fuzz_dxf's of 2026-12-24 kept one, a 14 KB DXF whose fit-point SPLINE, its numbers mangled
//   to 26 km, flattens to 60 020 vertices (20 s sanitized, 0.39 s in Release).
// At this budget each ends at the limit's error in under 5 s. Every sample and tests/data
// drawing flattens to under 1/20 of it, so the seeds still read whole.
#pragma once

#include <cstddef>

namespace kerf::fuzz {

constexpr size_t kFuzzMaxPoints = 20'000;

}  // namespace kerf::fuzz
