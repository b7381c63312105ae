// The readers' file-size limits (docs/formats.md, Limits): a file past its format's limit is
// refused before a byte of it is read, so a 2 GB download cannot exhaust the machine.
// It does NOT bound what a small file expands to (block and `use` fan-out): each reader counts
// that itself.
#pragma once

#include <cstdint>
#include <string>

namespace kerf::formats {

// SVG: libxml2 builds the whole document tree, several times the file's size.
constexpr std::uintmax_t kMaxSvgBytes = std::uintmax_t{256} << 20;
// Meshes: assimp holds the file and its scene; a 1 GiB binary STL is 20 million triangles.
constexpr std::uintmax_t kMaxMeshBytes = std::uintmax_t{1} << 30;

// Throws InputError "the file is 2.0 GiB, over the 256 MiB limit for SVG drawings" when the
// regular file at `path` is larger than `limit`; a missing file passes (the reader says so).
void refuse_larger_than(const std::string& path, std::uintmax_t limit, const std::string& what);

}  // namespace kerf::formats
