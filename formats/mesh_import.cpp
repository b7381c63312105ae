#include "formats/mesh_import.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "formats/input_error.hpp"
#include "formats/mesh_precheck.hpp"

namespace kerf::formats::mesh {
namespace {

struct PositionKey {
  uint64_t x, y, z;
  friend bool operator==(const PositionKey&, const PositionKey&) = default;
};

struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = k.x;
    h = (h ^ (h >> 31)) * 0x9E3779B97F4A7C15ull ^ k.y;
    h = (h ^ (h >> 31)) * 0x9E3779B97F4A7C15ull ^ k.z;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

uint64_t bits(double f) {
  f += 0.0;  // -0 and +0 are one position
  uint64_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// Vertex ids by exact position, for welding: open addressing over the soup's own vertices (a
// slot holds an id, the key is that vertex's bits), at most half full. A node-based map was
// about a tenth of a binary STL's import.
class PositionIds {
 public:
  // The id of w's position; w is added to `vertices` if the position is new.
  uint32_t id(const Vertex& w, std::vector<Vertex>& vertices) {
    if (2 * (vertices.size() + 1) > slots_.size()) rehash(vertices, std::max<size_t>(kMinSlots, 2 * slots_.size()));
    const PositionKey key = key_of(w);
    for (size_t h = PositionHash{}(key) & mask();; h = (h + 1) & mask()) {
      if (slots_[h] == kEmpty) {
        slots_[h] = static_cast<uint32_t>(vertices.size());
        vertices.push_back(w);
        return slots_[h];
      }
      if (key_of(vertices[slots_[h]]) == key) return slots_[h];
    }
  }

 private:
  static constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();
  static constexpr size_t kMinSlots = 1024;  // a power of two
  static PositionKey key_of(const Vertex& v) { return {bits(v.x), bits(v.y), bits(v.z)}; }
  size_t mask() const { return slots_.size() - 1; }
  void rehash(const std::vector<Vertex>& vertices, size_t slots) {
    slots_.assign(slots, kEmpty);
    for (uint32_t i = 0; i < vertices.size(); ++i) {
      size_t h = PositionHash{}(key_of(vertices[i])) & mask();
      while (slots_[h] != kEmpty) h = (h + 1) & mask();
      slots_[h] = i;
    }
  }
  std::vector<uint32_t> slots_;
};

// Affine map, rows of [R | t], in double so placing a mesh adds no float rounding.
struct Affine {
  double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};

  static Affine of(const aiMatrix4x4& a) {
    Affine r;
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 4; ++j) r.m[i][j] = a[i][j];
    return r;
  }
  friend Affine operator*(const Affine& p, const Affine& q) {
    Affine r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) {
        double v = j == 3 ? p.m[i][3] : 0.0;
        for (int k = 0; k < 3; ++k) v += p.m[i][k] * q.m[k][j];
        r.m[i][j] = v;
      }
    return r;
  }
  Vertex apply(const aiVector3D& p) const {
    const double x = p.x, y = p.y, z = p.z;
    return {m[0][0] * x + m[0][1] * y + m[0][2] * z + m[0][3],
            m[1][0] * x + m[1][1] * y + m[1][2] * z + m[1][3],
            m[2][0] * x + m[2][1] * y + m[2][2] * z + m[2][3]};
  }
};

// Node transforms are applied by Collector rather than by aiProcess_PreTransformVertices: in
// double, without merging meshes (so messages can name them), and never touching orphan meshes.
// Collector also welds vertices by exact position, so assimp's JoinIdenticalVertices (a spatial
// sort, most of the import's time on a binary STL) is left out; only positions are read, so
// dropping the other components first saves nothing.
constexpr unsigned kImportFlags = aiProcess_Triangulate;

const aiScene& checked(const Assimp::Importer& importer, const aiScene* scene, const std::string& path) {
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    // assimp catches std::bad_alloc itself and leaves its what() as the error
    if (why == "std::bad_alloc") throw std::bad_alloc();
    if (why.empty()) why = "unknown error";
    throw InputError(path, "", "assimp cannot read it: " + why);
  }
  return *scene;
}

class Collector {
 public:
  Collector(const std::string& path, const aiScene& scene, double scale)
      : path_(path), scene_(scene), uses_(scene.mNumMeshes, 0) {
    scale_.m[0][0] = scale_.m[1][1] = scale_.m[2][2] = scale;
  }

  Soup run() {
    if (scene_.mRootNode != nullptr) {
      count_uses(scene_.mRootNode, 0);
      place(scene_.mRootNode, scale_, 0);
    }
    // A node graph that places nothing (some importers): take the meshes as they are.
    if (placed_ == 0)
      for (unsigned m = 0; m < scene_.mNumMeshes; ++m) add(m, scale_);
    if (soup_.triangles.empty())
      throw InputError(path_, "",
                       soup_.skipped_primitives > 0
                           ? "the mesh has only points and lines, no triangles"
                           : "the file holds no triangles (an empty scene)");
    return std::move(soup_);
  }

 private:
  static constexpr int kMaxDepth = 1000;  // a node graph is a tree; this only stops a loop

  void count_uses(const aiNode* node, int depth) {
    if (depth > kMaxDepth) throw InputError(path_, "", "the scene's node graph is too deep");
    for (unsigned i = 0; i < node->mNumMeshes; ++i)
      if (node->mMeshes[i] < uses_.size()) ++uses_[node->mMeshes[i]];
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      if (node->mChildren[c] != nullptr) count_uses(node->mChildren[c], depth + 1);
  }

  void place(const aiNode* node, const Affine& parent, int depth) {
    const Affine here = parent * Affine::of(node->mTransformation);
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const unsigned m = node->mMeshes[i];
      if (m >= scene_.mNumMeshes)
        throw InputError(path_, "node '" + std::string(node->mName.C_Str()) + "'",
                         "refers to mesh " + std::to_string(m) + " of " +
                             std::to_string(scene_.mNumMeshes));
      add(m, here);
      ++placed_;
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      if (node->mChildren[c] != nullptr) place(node->mChildren[c], here, depth + 1);
  }

  void add(unsigned m, const Affine& where) {
    const aiMesh* mesh = scene_.mMeshes[m];
    std::string name = "mesh " + std::to_string(m);
    if (mesh != nullptr && mesh->mName.length > 0) name += " '" + std::string(mesh->mName.C_Str()) + "'";
    if (uses_[m] > 1) name += " (placement " + std::to_string(++instance_[m]) + ")";
    if (mesh == nullptr) return;
    const uint32_t part = static_cast<uint32_t>(soup_.mesh_names.size());
    soup_.mesh_names.push_back(name);
    // Vertices no face uses are left out, in index order, as JoinIdenticalVertices did (the
    // soup's numbering, and so the order sections are traced in, stays as it was).
    std::vector<char> used(mesh->mNumVertices, 0);
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
      for (unsigned k = 0; k < mesh->mFaces[f].mNumIndices; ++k)
        if (mesh->mFaces[f].mIndices[k] < mesh->mNumVertices) used[mesh->mFaces[f].mIndices[k]] = 1;
    std::vector<uint32_t> remap(mesh->mNumVertices);
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      if (!used[i]) continue;
      const aiVector3D& p = mesh->mVertices[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(path_, name,
                         "a vertex coordinate is not a finite number: (" + format_number(p.x) + ", " +
                             format_number(p.y) + ", " + format_number(p.z) + ")");
      const Vertex w = where.apply(p);
      if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
        throw InputError(path_, name, "its placement (node transform) is not finite");
      remap[i] = ids_.id(w, soup_.vertices);
    }
    uint32_t triangle_index = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) {
        ++soup_.skipped_primitives;
        continue;
      }
      Triangle t{{}, part, triangle_index++};
      for (int k = 0; k < 3; ++k) {
        const unsigned v = face.mIndices[k];
        if (v >= mesh->mNumVertices)
          throw InputError(path_, name + " face " + std::to_string(f),
                           "refers to vertex " + std::to_string(v) + " of " +
                               std::to_string(mesh->mNumVertices));
        t.v[k] = remap[v];
      }
      if (t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[2] == t.v[0]) continue;  // a repeated vertex
      for (uint32_t v : t.v) {
        soup_.zmin = std::min(soup_.zmin, soup_.vertices[v].z);
        soup_.zmax = std::max(soup_.zmax, soup_.vertices[v].z);
      }
      soup_.triangles.push_back(t);
    }
  }

  const std::string& path_;
  const aiScene& scene_;
  Affine scale_;
  std::vector<unsigned> uses_;
  std::unordered_map<unsigned, unsigned> instance_;
  PositionIds ids_;
  size_t placed_ = 0;
  Soup soup_;
};

}  // namespace

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

Soup import_soup(const std::string& path, double scale) {
  check_mesh_file(path);
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, kImportFlags);
  } catch (const std::bad_alloc&) {
    throw;  // the memory limit: run_isolated reports it
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("assimp cannot read it: ") + e.what());
  }
  return Collector(path, checked(importer, scene, path), scale).run();
}

Soup import_soup_from_memory(const std::string& bytes, const std::string& hint, double scale) {
  const std::string name = "<memory>." + hint;
  check_mesh_bytes(name, bytes, hint);
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), kImportFlags, hint.c_str());
  } catch (const std::exception& e) {
    throw InputError(name, "", std::string("assimp cannot read it: ") + e.what());
  }
  return Collector(name, checked(importer, scene, name), scale).run();
}

}  // namespace kerf::formats::mesh

namespace kerf::formats::mesh {
namespace {

std::string seconds(double s) { return format_number(s) + " s"; }

std::string child_death(const ChildResult& r, const ChildLimits& limits) {
  constexpr const char* kDamaged = ": the file is damaged or not a mesh assimp reads";
  switch (r.status) {
    case ChildStatus::Aborted:  // assimp's ai_assert prints its check, then aborts
      return "assimp aborted reading it (" + (r.diagnostic.empty() ? std::string("an internal check failed") : r.diagnostic) +
             ")" + kDamaged;
    case ChildStatus::Crashed:
      return "assimp crashed reading it (" + describe_signal(r.signal) + ")" + kDamaged;
    case ChildStatus::CpuLimit:
      return "assimp used more than " + seconds(limits.cpu_seconds) + " of CPU time reading it" + kDamaged;
    case ChildStatus::OutOfMemory:
      return "assimp needed more than its " + std::to_string(limits.memory_bytes >> 20) +
             " MiB memory budget reading it: the file is damaged, or its counts are far beyond its size";
    case ChildStatus::TimedOut:
      return "assimp did not finish reading it within " + seconds(limits.wall_seconds);
    case ChildStatus::Failed:
    case ChildStatus::Done:
      break;
  }
  return "the mesh reader's child process failed: " + r.detail;
}

}  // namespace

Soup import_soup_isolated(const std::string& path, double scale, const ChildLimits& limits) {
  check_mesh_file(path);  // here too, so a bad header costs no child
  const ChildResult r = run_isolated(limits, [&] {
    try {
      return encode(import_soup(path, scale));
    } catch (const InputError& e) {
      return encode_error(e.where(), e.reason());
    }
  });
  if (r.status != ChildStatus::Done) throw InputError(path, "", child_death(r, limits));
  return decode(path, r.output);
}

}  // namespace kerf::formats::mesh
