// Which groups of a DXF file the reader hands to dxflib. Outside any section all of them (a
// SECTION's name), and in HEADER all of them. In ENTITIES and BLOCKS: the group 0 of every
// record, and of its other groups only those whose values reach the collector (collector.cpp)
// through dxflib's callbacks. dxflib parses every number it stores through an istringstream,
// most of the reader's time, and kerf takes a record's handle, layer and colour from the
// structure check (scanner.hpp), not from dxflib; a TEXT, HATCH or DIMENSION is only counted.
// In the other sections (TABLES, CLASSES, OBJECTS, unknown ones) only group 0: kerf reads
// nothing of them through dxflib, and pass 1 does not check their numbers. dxflib's toReal
// read an empty one into a double it never set: fuzz_dxf read the same file twice and got two
// radii for a CIRCLE in a section named ENTETIIS. It does NOT read or check values. Private
// to the DXF reader.
#pragma once

#include <string_view>

#include "formats/dxf/records.hpp"

namespace kerf::formats::dxf {

// The records whose groups the collector reads, by what dxflib fills from them.
enum class Handed { None, Line, Arc, Circle, Ellipse, LwPolyline, Polyline, Vertex, Spline, Insert, Block };

// The kind of a record, from its group 0 value.
Handed handed_kind(std::string_view type);

// Whether dxflib is handed group `code` of a record of kind `kind` in `section` (group 0 always).
bool is_handed(Section section, Handed kind, int code);

}  // namespace kerf::formats::dxf
