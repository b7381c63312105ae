#include "formats/dxf/records.hpp"

namespace kerf::formats::dxf {

const char* section_name(Section s) {
  switch (s) {
    case Section::Header: return "HEADER";
    case Section::Classes: return "CLASSES";
    case Section::Tables: return "TABLES";
    case Section::Blocks: return "BLOCKS";
    case Section::Entities: return "ENTITIES";
    case Section::Objects: return "OBJECTS";
    case Section::Other: return "another";
    case Section::None: break;
  }
  return "no";
}

Section section_of(std::string_view n) {
  return n == "HEADER"     ? Section::Header
         : n == "CLASSES"  ? Section::Classes
         : n == "TABLES"   ? Section::Tables
         : n == "BLOCKS"   ? Section::Blocks
         : n == "ENTITIES" ? Section::Entities
         : n == "OBJECTS"  ? Section::Objects
                           : Section::Other;
}

std::string describe(const Record& r) {
  std::string s;
  s.reserve(64);  // the type, handle, line and the layer Builder::where appends, in one allocation
  s.append(r.type);
  if (!r.handle.empty()) s.append(" handle ").append(r.handle);
  s.append(" (line ").append(std::to_string(r.line)).append(")");
  return s;
}

bool is_sub_record(const std::string& type) { return type == "VERTEX" || type == "SEQEND"; }

}  // namespace kerf::formats::dxf
