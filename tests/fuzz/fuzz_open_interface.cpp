// libFuzzer target: kerf-sim's Open Interface byte parser, fed the input one byte at a time as the serial line would.
#include <cstddef>
#include <cstdint>

#include "sim/open_interface.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  kerf::sim::OiParser parser;
  for (size_t i = 0; i < size; ++i) (void)parser.feed(data[i]);
  return 0;
}
