// The DXF reader's text: how a group's value is typed (kind_of) and parsed (strictly, unlike
// dxflib), and how names and values are written into messages. No I/O, no geometry; private
// to the DXF reader (formats/dxf_reader.cpp and formats/dxf/).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace kerf::formats::dxf {

// What the DXF reference says a group code holds.
enum class ValueKind { Float, Int, Text };
ValueKind kind_of(int code);

// The value without surrounding blanks (and a trailing '\r').
std::string_view trim(std::string_view s);

// Parses like dxflib does for well-formed values (decimal, '.' or ','), and refuses
// what dxflib would silently turn into something else.
std::optional<double> parse_float(std::string_view v);
std::optional<long long> parse_int(std::string_view v);

// Block and layer names compare case-insensitively, by their upper-case form.
std::string upper(std::string_view s);
// A number in a message: 9 significant digits.
std::string num(double v);
// A value shown in a message: printable, short.
std::string quote(std::string_view v);

}  // namespace kerf::formats::dxf
