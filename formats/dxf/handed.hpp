// Which groups of the ENTITIES and BLOCKS sections the DXF reader hands to dxflib: the group 0
// of every record, and of its other groups only those whose values reach the collector
// (collector.cpp) through dxflib's callbacks. dxflib parses every number it stores through an
// istringstream, most of the reader's time, and kerf takes a record's handle, layer and colour
// from the structure check (scanner.hpp), not from dxflib; a TEXT, HATCH or DIMENSION is only
// counted. Other sections are handed whole. It does NOT read or check values. Private to the
// DXF reader.
#pragma once

#include <string_view>

namespace kerf::formats::dxf {

// The records whose groups the collector reads, by what dxflib fills from them.
enum class Handed { None, Line, Arc, Circle, Ellipse, LwPolyline, Polyline, Vertex, Spline, Insert, Block };

// The kind of a record of an entity section, from its group 0 value.
Handed handed_kind(std::string_view type);

// Whether dxflib is handed group `code` of a record of kind `kind` (group 0 always).
bool is_handed(Handed kind, int code);

}  // namespace kerf::formats::dxf
