// The bytes a mesh-reading child sends its parent: a tag, then a soup or an error.
// Both ends are the same program, so the layout is native; decode still checks every length,
// since a child that died mid-write sends a short message.
#include <cstring>
#include <type_traits>

#include "formats/input_error.hpp"
#include "formats/mesh_import.hpp"

namespace kerf::formats::mesh {
namespace {

constexpr char kTagSoup = 'S';
constexpr char kTagError = 'E';

template <typename T>
void put(std::string& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

void put_string(std::string& out, const std::string& s) {
  put(out, static_cast<uint64_t>(s.size()));
  out += s;
}

template <typename T>
void put_vector(std::string& out, const std::vector<T>& v) {
  put(out, static_cast<uint64_t>(v.size()));
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

class Reader {
 public:
  Reader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

  template <typename T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  std::string get_string() {
    const uint64_t n = get<uint64_t>();
    return std::string(take(n), n);
  }
  template <typename T>
  std::vector<T> get_vector() {
    const uint64_t n = get<uint64_t>();
    if (n > bytes_.size() / sizeof(T)) broken();
    std::vector<T> v(n);
    std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }

 private:
  const char* take(uint64_t n) {
    if (n > bytes_.size() - at_) broken();
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  [[noreturn]] void broken() const {
    throw InputError(path_, "", "the mesh reader's child process sent a short or garbled result");
  }
  const std::string& path_;
  const std::string& bytes_;
  size_t at_ = 0;
};

}  // namespace

std::string encode(const Soup& soup) {
  std::string out(1, kTagSoup);
  size_t names = 0;
  for (const std::string& name : soup.mesh_names) names += sizeof(uint64_t) + name.size();
  out.reserve(1 + 6 * sizeof(uint64_t) + soup.vertices.size() * sizeof(Vertex) +
              soup.triangles.size() * sizeof(Triangle) + names);
  put_vector(out, soup.vertices);
  put_vector(out, soup.triangles);
  put(out, static_cast<uint64_t>(soup.mesh_names.size()));
  for (const std::string& name : soup.mesh_names) put_string(out, name);
  put(out, soup.skipped_primitives);
  put(out, soup.zmin);
  put(out, soup.zmax);
  return out;
}

std::string encode_error(const std::string& where, const std::string& reason) {
  std::string out(1, kTagError);
  put_string(out, where);
  put_string(out, reason);
  return out;
}

Soup decode(const std::string& path, const std::string& bytes) {
  Reader in(path, bytes);
  const char tag = in.get<char>();
  if (tag == kTagError) {
    std::string where = in.get_string();
    std::string reason = in.get_string();
    throw InputError(path, std::move(where), std::move(reason));
  }
  if (tag != kTagSoup) throw InputError(path, "", "the mesh reader's child process sent a garbled result");
  Soup soup;
  soup.vertices = in.get_vector<Vertex>();
  soup.triangles = in.get_vector<Triangle>();
  const uint64_t names = in.get<uint64_t>();
  for (uint64_t i = 0; i < names; ++i) soup.mesh_names.push_back(in.get_string());
  soup.skipped_primitives = in.get<uint64_t>();
  soup.zmin = in.get<double>();
  soup.zmax = in.get<double>();
  for (const Triangle& t : soup.triangles)
    if (t.mesh >= soup.mesh_names.size() || t.v[0] >= soup.vertices.size() ||
        t.v[1] >= soup.vertices.size() || t.v[2] >= soup.vertices.size())
      throw InputError(path, "", "the mesh reader's child process sent a garbled result");
  return soup;
}

}  // namespace kerf::formats::mesh
