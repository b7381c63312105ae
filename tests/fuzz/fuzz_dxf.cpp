// libFuzzer target: the DXF reader (the structure scan, dxflib, block expansion, chaining). Only InputError may leave it.
#include <cstddef>
#include <cstdint>

#include "formats/readers.hpp"
#include "tests/fuzz/fuzz_budget.hpp"
#include "tests/fuzz/memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const kerf::fuzz::MemoryFile file(data, size);
  kerf::formats::ReadOptions options;
  options.max_points = kerf::fuzz::kFuzzMaxPoints;
  try {
    kerf::formats::read_dxf(file.path(), options);
  } catch (const kerf::formats::InputError&) {
  }
  return 0;
}
