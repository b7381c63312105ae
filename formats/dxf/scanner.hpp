// Pass 1 of the DXF reader: a strict check of the group stream (structure, numbers, counts),
// because dxflib accepts anything: it reads "nan" as 0, trusts vertex counts for allocation
// and writes out of bounds on some malformed polylines. It also records every entity (type,
// handle, layer, line, block) so errors and warnings can name them (records.hpp).
// It does NOT read geometry (dxflib does, collector.hpp) or apply the layer rules (builder.hpp).
// Private to the DXF reader.
#pragma once

#include <string>

#include "formats/dxf/records.hpp"

namespace kerf::formats::dxf {

// Checks the whole of `text` (the bytes of `file`) and returns its records, or throws
// InputError naming the line or record and what is wrong. Refuses binary DXF, UTF-16, lines
// dxflib would split, more than kMaxRecords records, and counts that would put dxflib's
// arrays out of bounds.
// `split` (records.hpp): whether it may run in two parts on two threads, from 2 MiB.
Scan scan_groups(const std::string& file, const std::string& text, Split split = Split::Allowed);

}  // namespace kerf::formats::dxf
