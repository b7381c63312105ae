// What the DXF structure check (scanner.hpp) records of a file: one Record per group 0, in
// file order, and which records are model space and which belong to each block. Plain data:
// it does not parse (scanner.cpp) and holds no entity geometry (entities.hpp). Private to the
// DXF reader.
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace kerf::formats::dxf {

enum class Section { None, Header, Classes, Tables, Blocks, Entities, Objects, Other };

// Whether a pass over a large drawing may run in two parts on two threads (the structure scan
// from 2 MiB, dxflib's from 10^4 records). The result and the error are the same either way:
// tests/formats/dxf_split_test.cpp and fuzz_dxf compare Always with Never.
enum class Split {
  Allowed,  // from the sizes where a second thread pays
  Never,
  Always,   // wherever a cut can be found, whatever the size: for the tests and fuzz_dxf
};

// "HEADER", ..., "another" for an unknown section, "no" for none.
const char* section_name(Section s);
// The section a SECTION's name (group 2) opens: Other for a name DXF does not define.
Section section_of(std::string_view name);

// One record per group 0 of the file, in file order (the same order dxflib sees).
struct Record {
  std::string type;
  size_t line = 0;
  Section section = Section::None;
  std::string handle;
  std::string layer = "0";
  std::string name;  // group 2: block name of BLOCK and INSERT
  int flags = 0;     // group 70
  int colour = 0;    // group 62; a LAYER with a negative colour is off
  bool paper_space = false;
  // Counts declared for dxflib's arrays (90 LWPOLYLINE, 72/73/74 SPLINE, 76 LEADER),
  // and the groups really present.
  std::map<int, long long> declared;
  size_t n10 = 0, n11 = 0, n40 = 0, n41 = 0;

  friend bool operator==(const Record&, const Record&) = default;
};

// How messages name a record: "LINE handle 2F (line 120)".
std::string describe(const Record& r);

// VERTEX and SEQEND belong to the POLYLINE before them, not to a block or model space.
bool is_sub_record(const std::string& type);

struct BlockDef {
  size_t record = 0;
  std::vector<size_t> entities;

  friend bool operator==(const BlockDef&, const BlockDef&) = default;
};

struct Scan {
  std::vector<Record> records;
  std::vector<size_t> model;               // entities of the ENTITIES section
  std::map<std::string, BlockDef> blocks;  // by upper-case name
  bool has_entities = false;
  std::set<std::string> layers;          // layers named by entities
  std::set<std::string> hidden_layers;   // upper-case names of frozen or off layers
  int parts = 1;  // 2 when the scan ran in two parts on two threads (scanner.hpp)
};

}  // namespace kerf::formats::dxf
