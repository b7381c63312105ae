// libFuzzer target: the DXF reader (the structure scan, dxflib, block expansion, chaining). Only
// InputError may leave it. Then the reader's two-thread passes against one pass on the same
// bytes: the structure scan and dxflib's pass, each split wherever a cut can be found
// (Split::Always, whatever the size), must give what they give unsplit (Split::Never): the same
// records and entity data, or the same error. A difference aborts, so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "formats/dxf/collector.hpp"
#include "formats/dxf/scanner.hpp"
#include "formats/readers.hpp"
#include "tests/fuzz/fuzz_budget.hpp"
#include "tests/fuzz/memory_file.hpp"

namespace {

namespace fd = kerf::formats::dxf;
using kerf::formats::InputError;

[[noreturn]] void differ(const char* what) {
  std::fprintf(stderr, "fuzz_dxf: %s on one thread and on two differ\n", what);
  std::abort();
}

// A pass's result or the message of its InputError.
template <class T>
struct Outcome {
  std::optional<T> value;
  std::string error;
};

Outcome<fd::Scan> scan(const std::string& path, const std::string& text, fd::Split split) {
  try {
    return {fd::scan_groups(path, text, split), {}};
  } catch (const InputError& e) {
    return {std::nullopt, e.what()};
  }
}

Outcome<fd::Entities> collect(const std::string& path, const std::string& text, const fd::Scan& s,
                              fd::Split split) {
  try {
    return {fd::collect_entities(path, text, s, split), {}};
  } catch (const InputError& e) {
    return {std::nullopt, e.what()};
  }
}

bool same(const fd::Scan& a, const fd::Scan& b) {
  return a.records == b.records && a.model == b.model && a.blocks == b.blocks &&
         a.has_entities == b.has_entities && a.layers == b.layers && a.hidden_layers == b.hidden_layers;
}

void compare_splits(const std::string& path, const std::string& text) {
  const Outcome<fd::Scan> one = scan(path, text, fd::Split::Never);
  const Outcome<fd::Scan> two = scan(path, text, fd::Split::Always);
  if (one.error != two.error || one.value.has_value() != two.value.has_value()) differ("the scans");
  if (!one.value) return;
  if (!same(*one.value, *two.value)) differ("the scans");
  const Outcome<fd::Entities> a = collect(path, text, *one.value, fd::Split::Never);
  const Outcome<fd::Entities> b = collect(path, text, *one.value, fd::Split::Always);
  if (a.error != b.error || a.value.has_value() != b.value.has_value()) differ("dxflib's passes");
  if (a.value && (a.value->data != b.value->data || a.value->insunits != b.value->insunits))
    differ("dxflib's passes");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const kerf::fuzz::MemoryFile file(data, size);
  kerf::formats::ReadOptions options;
  options.max_points = kerf::fuzz::kFuzzMaxPoints;
  try {
    kerf::formats::read_dxf(file.path(), options);
  } catch (const InputError&) {
  }
  compare_splits(file.path(), std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
