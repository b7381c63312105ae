// Checks a mesh file's header and counts against its size before assimp reads it: assimp
// trusts both and crashes, aborts or loops on a file that lies.
//   - PLY: the header must be complete and well formed (known format, types and keywords),
//     and its element counts must fit the bytes after it.
//   - binary STL: 84 + 50 bytes per declared triangle must be the file's size (unless the file
//     is ASCII STL, "solid ...").
//   - OFF: the vertex and face counts must fit the file.
//   - 3MF: the file must be a ZIP archive.
//
// Use: check_mesh_file(path) (or check_mesh_bytes for bytes in memory, with assimp's format
// hint) before assimp; it returns quietly for plausible files and other formats, and throws
// InputError naming the header line otherwise.
// It does NOT read the body: values and face indices are left to assimp (run isolated).
#pragma once

#include <string>

namespace kerf::formats {

void check_mesh_file(const std::string& path);
// `hint`: the format as a lower-case extension without the dot ("ply", "stl", ...).
void check_mesh_bytes(const std::string& name, const std::string& bytes, const std::string& hint);

}  // namespace kerf::formats
