// libFuzzer target: kerf-run's pose datagram parser; what it accepts must be finite with quality in [0, 1].
#include <cstddef>
#include <cstdint>

#include <cmath>
#include <cstdlib>
#include <string_view>

#include "executor/pose_feed.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto pose = kerf::executor::parse_pose_datagram(std::string_view(reinterpret_cast<const char*>(data), size));
  if (pose && !(std::isfinite(pose->t) && std::isfinite(pose->x) && std::isfinite(pose->y) &&
                std::isfinite(pose->theta) && pose->quality >= 0 && pose->quality <= 1))
    std::abort();  // the documented contract broken
  return 0;
}
