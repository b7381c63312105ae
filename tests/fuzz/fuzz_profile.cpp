// libFuzzer target: the tool and robot profile readers (toml++). Only InputError may leave them.
#include <cstddef>
#include <cstdint>

#include "formats/input_error.hpp"
#include "formats/profile.hpp"
#include "tests/fuzz/memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const kerf::fuzz::MemoryFile file(data, size);
  try {
    kerf::formats::read_tool_profile(file.path());
  } catch (const kerf::formats::InputError&) {
  }
  try {
    kerf::formats::read_robot_profile(file.path());
  } catch (const kerf::formats::InputError&) {
  }
  return 0;
}
