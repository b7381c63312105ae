// libFuzzer target: the SVG reader (libxml2, svg++, use expansion, chaining). Only InputError may leave it.
#include <cstddef>
#include <cstdint>

#include "formats/readers.hpp"
#include "tests/fuzz/memory_file.hpp"

namespace {

// The points budget of this target, below kerf's 1.5 million (geometry/point_budget.hpp), as
// -max_len bounds the input: the fuzzer is here for the reader's logic, not for the region's
// cost at scale, which the bench measures (tests/bench, docs/performance.md). A few KB of
// mangled cubics can flatten to 10^5 crossing vertices; CGAL's arrangement then took 12 to 27 s
// of CPU in this sanitized build (0.4 to 1.6 s in Release), over the 10 s that scripts/fuzz
// calls a hang, and fuzz_svg's campaigns of 2026-12-23 stopped on six such inputs. At this
// budget the slowest of them ends at the limit's error in under 5 s. Every sample and
// tests/data drawing flattens to under 1/20 of it, so the seeds still read whole.
constexpr size_t kFuzzMaxPoints = 20'000;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const kerf::fuzz::MemoryFile file(data, size);
  kerf::formats::ReadOptions options;
  options.max_points = kFuzzMaxPoints;
  try {
    kerf::formats::read_svg(file.path(), options);
  } catch (const kerf::formats::InputError&) {
  }
  return 0;
}
