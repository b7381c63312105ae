// libFuzzer target: the run-log and truth-log reader. Only InputError may leave it.
#include <cstddef>
#include <cstdint>

#include "formats/input_error.hpp"
#include "formats/run_log.hpp"
#include "tests/fuzz/memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const kerf::fuzz::MemoryFile file(data, size);
  try {
    kerf::formats::read_log(file.path());
  } catch (const kerf::formats::InputError&) {
  }
  return 0;
}
