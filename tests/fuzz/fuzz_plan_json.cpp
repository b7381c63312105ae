// libFuzzer target: the plan.json reader. Only InputError may leave it.
#include <cstddef>
#include <cstdint>

#include <string>

#include "exporters/plan_json_read.hpp"
#include "formats/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    kerf::exporters::parse_plan_file(std::string(reinterpret_cast<const char*>(data), size), "fuzz.plan.json");
  } catch (const kerf::formats::InputError&) {
  }
  return 0;
}
