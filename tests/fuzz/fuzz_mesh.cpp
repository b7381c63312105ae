// libFuzzer target: assimp from memory, with every format hint assimp knows, then kerf's soup
// collection. An input "stl\n<bytes>" uses that hint (the seed corpus is made so); otherwise
// the first byte picks one. This runs assimp in-process, so its crashes are
// findings here even though kerf itself reads meshes in a child process (isolated_call.hpp):
// each one found is a regression test that the child keeps kerf alive (tests/bad/mesh/).
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "formats/input_error.hpp"
#include "formats/mesh_import.hpp"

namespace {

std::vector<std::string> hints() {
  aiString list;
  Assimp::Importer().GetExtensionList(list);  // "*.3ds;*.obj;..."
  std::vector<std::string> out;
  std::stringstream s(list.C_Str());
  for (std::string item; std::getline(s, item, ';');)
    if (item.rfind("*.", 0) == 0) out.push_back(item.substr(2));
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::vector<std::string> kHints = hints();
  constexpr size_t kLongestHint = 8;
  if (size == 0 || kHints.empty()) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::string hint = kHints[data[0] % kHints.size()];
  size_t skip = 1;
  const size_t newline = bytes.find('\n');
  if (newline != std::string::npos && newline <= kLongestHint &&
      std::find(kHints.begin(), kHints.end(), bytes.substr(0, newline)) != kHints.end()) {
    hint = bytes.substr(0, newline);
    skip = newline + 1;
  }
  try {
    kerf::formats::mesh::import_soup_from_memory(bytes.substr(skip), hint, 1.0);
  } catch (const kerf::formats::InputError&) {
  }
  return 0;
}
