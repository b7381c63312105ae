#include "formats/dxf/handed.hpp"

#include <algorithm>
#include <array>
#include <vector>
#include <utility>

namespace kerf::formats::dxf {
namespace {

// The groups each kind's dxflib callback reads and the collector uses (entities.hpp's fields),
// in the entity's own terms: the z of points (30-37) and the elevation are not among them,
// kerf's geometry being plane (a tilted entity is told by its extrusion, 210-230).
constexpr std::array<int, 3> kExtrusion = {210, 220, 230};

std::vector<int> codes_of(Handed kind) {
  switch (kind) {
    case Handed::Line: return {10, 20, 11, 21};
    case Handed::Arc: return {10, 20, 40, 50, 51};
    case Handed::Circle: return {10, 20, 40};
    case Handed::Ellipse: return {10, 20, 11, 21, 40, 41, 42};
    case Handed::LwPolyline: return {90, 70, 10, 20, 42};
    case Handed::Polyline: return {70};
    // dxflib drops a VERTEX whose flags (70) say it is a polyface mesh's face.
    case Handed::Vertex: return {10, 20, 42, 70};
    case Handed::Spline: return {70, 71, 72, 73, 74, 12, 22, 13, 23, 40, 10, 20, 41, 11, 21};
    case Handed::Insert: return {2, 10, 20, 41, 42, 50, 70, 71, 44, 45};
    case Handed::Block: return {2, 70, 10, 20};
    case Handed::None: break;
  }
  return {};
}

bool takes_extrusion(Handed kind) {
  return kind == Handed::Arc || kind == Handed::Circle || kind == Handed::Ellipse ||
         kind == Handed::LwPolyline || kind == Handed::Polyline || kind == Handed::Insert;
}

constexpr int kMaxCode = 1071;
constexpr size_t kKinds = static_cast<size_t>(Handed::Block) + 1;

// table[kind][code]: handed or not.
using Table = std::array<std::array<bool, kMaxCode + 1>, kKinds>;

Table make_table() {
  Table t{};
  for (size_t k = 0; k < kKinds; ++k) {
    const auto kind = static_cast<Handed>(k);
    t[k][0] = true;
    for (int c : codes_of(kind)) t[k][static_cast<size_t>(c)] = true;
    if (takes_extrusion(kind))
      for (int c : kExtrusion) t[k][static_cast<size_t>(c)] = true;
  }
  return t;
}

const Table& table() {
  static const Table t = make_table();
  return t;
}

}  // namespace

Handed handed_kind(std::string_view type) {
  static constexpr std::pair<std::string_view, Handed> kKindsByType[] = {
      {"LINE", Handed::Line},         {"ARC", Handed::Arc},           {"CIRCLE", Handed::Circle},
      {"ELLIPSE", Handed::Ellipse},   {"LWPOLYLINE", Handed::LwPolyline},
      {"POLYLINE", Handed::Polyline}, {"VERTEX", Handed::Vertex},     {"SPLINE", Handed::Spline},
      {"INSERT", Handed::Insert},     {"BLOCK", Handed::Block}};
  for (const auto& [name, kind] : kKindsByType)
    if (type == name) return kind;
  return Handed::None;
}

bool is_handed(Section section, Handed kind, int code) {
  switch (section) {
    case Section::None:
    case Section::Header: return true;
    case Section::Entities:
    case Section::Blocks:
      if (code < 0 || code > kMaxCode) return true;  // the structure check refuses these anyway
      return table()[static_cast<size_t>(kind)][static_cast<size_t>(code)];
    case Section::Classes:
    case Section::Tables:
    case Section::Objects:
    case Section::Other: break;
  }
  return code == 0;
}

}  // namespace kerf::formats::dxf
