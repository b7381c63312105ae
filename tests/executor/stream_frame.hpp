// A Create sensor-stream frame for packets 7 (bumps and wheel drops) and 14 (overcurrents)
// with a correct checksum, written from the Open Interface spec, for the executor's tests.
#pragma once

#include <cstdint>
#include <vector>

namespace kerf::test {

inline std::vector<std::uint8_t> stream_frame(std::uint8_t p7, std::uint8_t p14) {
  std::vector<std::uint8_t> f{19, 4, 7, p7, 14, p14};
  unsigned sum = 0;
  for (std::uint8_t b : f) sum += b;
  f.push_back(static_cast<std::uint8_t>((256 - (sum & 0xFF)) & 0xFF));
  return f;
}

}  // namespace kerf::test
