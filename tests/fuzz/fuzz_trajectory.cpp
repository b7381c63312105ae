// libFuzzer target: the trajectory reader (S.traj.csv). Only InputError may leave it.
#include <cstddef>
#include <cstdint>

#include "formats/trajectory.hpp"
#include "tests/fuzz/memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const kerf::fuzz::MemoryFile file(data, size);
  try {
    kerf::formats::read_trajectory(file.path());
  } catch (const kerf::formats::InputError&) {
  }
  return 0;
}
