// Meshes through assimp into a triangle soup: every mesh placed in the scene, in world
// coordinates (mm), vertices welded by exact position. This is the only code that calls
// assimp; mesh_reader.cpp turns the soup into an outline.
//
// Use: import_soup_isolated() from readers (assimp runs in a child process, so its crashes,
// aborts and endless loops become InputErrors); import_soup() or import_soup_from_memory()
// in-process where a crash is wanted (the fuzz target) or the input is trusted.
// PLY files are checked against their header before assimp sees them (mesh_precheck.hpp).
// It does NOT slice or project: see mesh_reader.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "formats/isolated_call.hpp"

namespace kerf::formats::mesh {

struct Vertex {
  double x, y, z;
};

struct Triangle {
  std::array<uint32_t, 3> v;
  uint32_t mesh;  // index into Soup::mesh_names
  uint32_t face;  // index among the mesh's triangles after assimp's triangulation
};

struct Soup {
  std::vector<Vertex> vertices;
  std::vector<Triangle> triangles;
  std::vector<std::string> mesh_names;  // "mesh 0 'bracket'", per placed mesh
  uint64_t skipped_primitives = 0;      // points and lines
  double zmin = std::numeric_limits<double>::infinity();
  double zmax = -std::numeric_limits<double>::infinity();
};

// Reads `path` with assimp in this process. `scale` is mm per file unit. Throws InputError.
Soup import_soup(const std::string& path, double scale);

// The same from bytes; `hint` is assimp's format hint (a file extension without the dot).
Soup import_soup_from_memory(const std::string& bytes, const std::string& hint, double scale);

// import_soup in a child process under `limits`; the child's death (signal, CPU or memory
// limit, timeout) is one InputError naming what happened.
Soup import_soup_isolated(const std::string& path, double scale, const ChildLimits& limits);

// The wire format between the child and the parent (an InputError travels as one too).
std::string encode(const Soup& soup);
std::string encode_error(const std::string& where, const std::string& reason);
Soup decode(const std::string& path, const std::string& bytes);  // rethrows a sent InputError

// Six significant digits, for messages.
std::string format_number(double v);

}  // namespace kerf::formats::mesh
