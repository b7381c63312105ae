#include "formats/mesh_precheck.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "formats/input_error.hpp"

namespace kerf::formats {
namespace {

// A PLY header is a few hundred bytes; 64 KiB allows thousands of comment lines, and a file
// whose first 64 KiB hold no end_header is not a PLY header (tests/bad/mesh/ply_*).
constexpr size_t kMaxHeaderBytes = 64 * 1024;

enum class Encoding { Ascii, BinaryLittle, BinaryBig };

struct Property {
  size_t bytes = 0;        // a scalar's size, or a list's count size
  bool list = false;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  size_t line = 0;
};

const std::map<std::string, size_t>& type_sizes() {
  static const std::map<std::string, size_t> sizes = {
      {"char", 1},   {"uchar", 1},  {"int8", 1},    {"uint8", 1},  {"short", 2},   {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},     {"uint", 4},   {"int32", 4},   {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  return sizes;
}

class HeaderCheck {
 public:
  // magic_line: the line that holds "ply" (2 when one line end comes first).
  HeaderCheck(const std::string& name, const std::string& head, uint64_t file_size, size_t magic_line)
      : name_(name), head_(head), file_size_(file_size), magic_line_(magic_line) {}

  void run() {
    std::istringstream in(head_);
    std::string line;
    size_t body_start = 0;
    bool ended = false;
    while (std::getline(in, line)) {
      ++line_no_;
      if (in.eof()) break;  // a last line without its end of line: the header is cut off
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line_no_ <= magic_line_) continue;  // the magic, checked by the caller
      std::istringstream words(line);
      std::string keyword;
      words >> keyword;
      if (keyword == "end_header") {
        ended = true;
        body_start = static_cast<size_t>(in.tellg());
        break;
      }
      if (keyword == "format") format(words);
      else if (keyword == "element") element(words);
      else if (keyword == "property") property(words);
      else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty())
        fail("unknown header keyword '" + keyword + "'");
    }
    if (!ended) {
      line_no_ = 0;
      fail(head_.size() >= kMaxHeaderBytes ? "no end_header in the first 64 KiB"
                                          : "the header has no end_header line (the file is truncated)");
    }
    if (!encoding_) fail_at(0, "the header has no format line");
    check_size(file_size_ - body_start);
  }

 private:
  void format(std::istringstream& words) {
    std::string kind, version;
    words >> kind >> version;
    if (kind == "ascii") encoding_ = Encoding::Ascii;
    else if (kind == "binary_little_endian") encoding_ = Encoding::BinaryLittle;
    else if (kind == "binary_big_endian") encoding_ = Encoding::BinaryBig;
    else fail("unknown format '" + kind + "'");
    if (version != "1.0") fail("unknown version '" + version + "' (PLY 1.0 only)");
  }

  void element(std::istringstream& words) {
    Element e;
    std::string count;
    words >> e.name >> count;
    const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), e.count);
    if (ec != std::errc() || end != count.data() + count.size() || count.empty())
      fail("element '" + e.name + "' has count '" + count + "', not a whole number");
    e.line = line_no_;
    elements_.push_back(std::move(e));
  }

  void property(std::istringstream& words) {
    if (elements_.empty()) fail("a property before any element");
    std::string type, name;
    words >> type;
    Property p;
    if (type == "list") {
      std::string count_type, item_type;
      words >> count_type >> item_type >> name;
      p.list = true;
      p.bytes = size_of(count_type);
      size_of(item_type);
    } else {
      words >> name;
      p.bytes = size_of(type);
    }
    if (name.empty()) fail("a property without a name");
    elements_.back().properties.push_back(p);
  }

  size_t size_of(const std::string& type) {
    const auto it = type_sizes().find(type);
    if (it == type_sizes().end()) fail("unknown property type '" + type + "'");
    return it->second;
  }

  // Every row needs at least this much: in binary the scalars' sizes and each list's count;
  // in ASCII one digit and one separator per value.
  void check_size(uint64_t body) {
    for (const Element& e : elements_) {
      uint64_t row = 0;
      for (const Property& p : e.properties) row += *encoding_ == Encoding::Ascii ? 2 : p.bytes;
      if (row == 0) continue;
      if (e.count > body / row)
        fail_at(e.line, "element '" + e.name + "' declares " + std::to_string(e.count) +
                            " rows, but the " + std::to_string(body) + " bytes after the header hold at most " +
                            std::to_string(body / row));
      body -= e.count * row;
    }
  }

  [[noreturn]] void fail(const std::string& why) const { fail_at(line_no_, why); }
  [[noreturn]] void fail_at(size_t line, const std::string& why) const {
    throw InputError(name_, line > 0 ? "PLY header line " + std::to_string(line) : "PLY header", why);
  }

  const std::string& name_;
  const std::string& head_;
  uint64_t file_size_;
  size_t magic_line_;
  size_t line_no_ = 0;
  std::optional<Encoding> encoding_;
  std::vector<Element> elements_;
};

// assimp's PLY importer skips one line end before its magic: it reads "\nply" and "\r\nply"
// as PLY, and refuses "\n\nply", " ply" and "\rply". Found by fuzz_mesh: a header without
// end_header after a blank first line held assimp for kerf's whole 10 s CPU limit
// (tests/bad/mesh/ply_blank_first_line.ply). Returns where the magic may start.
size_t ply_magic_at(const std::string& head) {
  if (head.rfind("\r\n", 0) == 0) return 2;
  return head.rfind('\n', 0) == 0 ? 1 : 0;
}

bool is_ply(const std::string& head) {
  return head.rfind("ply\n", 0) == 0 || head.rfind("ply\r\n", 0) == 0;
}

// assimp's PLY importer takes any first line that starts "ply" in either case ("ply~",
// "PLYx"), then reads on: a .ply file whose magic is only that gets the header check too
// (tests/bad/mesh/ply_magic_suffix.ply, found by fuzz_mesh: assimp loops on it).
bool starts_like_ply(const std::string& head) {
  return head.size() >= 3 && std::tolower(static_cast<unsigned char>(head[0])) == 'p' &&
         std::tolower(static_cast<unsigned char>(head[1])) == 'l' &&
         std::tolower(static_cast<unsigned char>(head[2])) == 'y';
}

// Binary STL: an 80-byte header, a 32-bit little-endian triangle count, 50 bytes a triangle.
// assimp takes a file of exactly that size as binary, else one starting "solid" as ASCII.
constexpr uint64_t kStlHeaderBytes = 84;
constexpr uint64_t kStlTriangleBytes = 50;

void check_stl(const std::string& name, const std::string& head, uint64_t size) {
  if (size >= kStlHeaderBytes && head.size() >= kStlHeaderBytes) {
    const auto* b = reinterpret_cast<const unsigned char*>(head.data() + 80);
    const uint64_t count = uint64_t{b[0]} | uint64_t{b[1]} << 8 | uint64_t{b[2]} << 16 | uint64_t{b[3]} << 24;
    if (kStlHeaderBytes + kStlTriangleBytes * count == size) return;
    size_t i = 0;
    while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
    if (head.compare(i, 5, "solid") == 0) return;  // ASCII STL
    throw InputError(name, "binary STL header",
                     "declares " + std::to_string(count) + " triangles (" +
                         std::to_string(kStlHeaderBytes + kStlTriangleBytes * count) + " bytes), but the file has " +
                         std::to_string(size) + " bytes: it is truncated or damaged");
  }
  if (head.rfind("solid", 0) != 0)
    throw InputError(name, "", "too short for a binary STL (" + std::to_string(size) +
                                   " bytes, under the 84-byte header) and not ASCII STL (\"solid ...\")");
}

// OFF: "OFF", then "V F E"; every vertex needs three numbers and every face a count and an
// index, at least two bytes each.
void check_off(const std::string& name, const std::string& head, uint64_t size) {
  // The header's words, '#' comments dropped.
  std::istringstream lines(head);
  std::vector<std::string> words;
  for (std::string line; words.size() < 3 && std::getline(lines, line);) {
    std::istringstream in(line.substr(0, line.find('#')));
    for (std::string w; words.size() < 3 && in >> w;) words.push_back(w);
  }
  if (words.size() < 3 || words[0] != "OFF") return;  // COFF, NOFF, 4OFF ...: left to assimp
  const std::string& v = words[1];
  const std::string& f = words[2];
  uint64_t nv = 0, nf = 0;
  const auto [e1, c1] = std::from_chars(v.data(), v.data() + v.size(), nv);
  const auto [e2, c2] = std::from_chars(f.data(), f.data() + f.size(), nf);
  if (c1 != std::errc() || c2 != std::errc() || e1 != v.data() + v.size() || e2 != f.data() + f.size())
    throw InputError(name, "OFF header", "the counts '" + v + " " + f + "' are not whole numbers");
  constexpr uint64_t kVertexBytes = 6, kFaceBytes = 4;
  if (nv > size / kVertexBytes || nf > size / kFaceBytes || nv * kVertexBytes + nf * kFaceBytes > size)
    throw InputError(name, "OFF header",
                     "declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                         " faces, more than the file's " + std::to_string(size) + " bytes can hold");
}

void check_3mf(const std::string& name, const std::string& head) {
  if (head.rfind(std::string("PK\x03\x04", 4), 0) != 0)
    throw InputError(name, "", "not a 3MF file: a 3MF file is a ZIP archive, and this one does not start like one");
}

void check(const std::string& name, const std::string& head, uint64_t size, const std::string& hint) {
  if (size == 0) throw InputError(name, "", "the file is empty");
  // Only a .ply gets the magic after a line end: another extension picks its own importer,
  // and a line "ply" in an OBJ, say, is not a PLY header.
  const size_t magic = hint == "ply" ? ply_magic_at(head) : 0;
  const std::string after = head.substr(magic, 8);
  if (is_ply(after) || (hint == "ply" && starts_like_ply(after)))
    HeaderCheck(name, head, size, magic == 0 ? 1 : 2).run();
  else if (hint == "stl") check_stl(name, head, size);
  else if (hint == "off") check_off(name, head, size);
  else if (hint == "3mf") check_3mf(name, head);
}

}  // namespace

void check_mesh_bytes(const std::string& name, const std::string& bytes, const std::string& hint) {
  check(name, bytes.substr(0, kMaxHeaderBytes), bytes.size(), hint);
}

void check_mesh_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // assimp reports what cannot be opened
  std::string head(kMaxHeaderBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  in.clear();
  in.seekg(0, std::ios::end);
  const uint64_t size = static_cast<uint64_t>(in.tellg());
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  check(path, head, size, ext.empty() ? ext : ext.substr(1));
}

}  // namespace kerf::formats
