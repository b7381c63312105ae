// Pass 2 of the DXF reader: dxflib reads the entity data of a file the structure check
// (scanner.hpp) has passed. Each dxflib callback is tied to the record of pass 1 it belongs
// to (dxflib completes an entity when the next group 0 arrives), so entity i of the result
// is the data of record i. It does NOT check structure or values (pass 1 did) and draws
// nothing (builder.hpp). dxflib stays inside collector.cpp. Private to the DXF reader.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "formats/dxf/entities.hpp"
#include "formats/dxf/records.hpp"

namespace kerf::formats::dxf {

struct Entities {
  std::vector<Data> data;         // one per record; monostate where dxflib gave nothing
  std::optional<int> insunits;    // the header's $INSUNITS
};

// dxflib's pass is split in two, on two threads, from this many records: below it the thread
// costs more than it saves (a 10^4-LINE sheet reads in about 30 ms).
constexpr size_t kMinRecordsToSplit = 10'000;

// The record at which collect_entities starts its second pass, on another thread: the first
// from the middle of model space on that is, with the record before it, an entity of the
// ENTITIES section after which dxflib keeps nothing (collector.cpp, self_contained). None with
// Split::Never, for a drawing of fewer than kMinRecordsToSplit records unless Split::Always,
// or with no such pair.
std::optional<size_t> split_record(const Scan& scan, Split split = Split::Allowed);

// Runs dxflib over `text`, the bytes of `file` that `scan` was made of. Throws InputError when
// its entities and `scan`'s records disagree.
Entities collect_entities(const std::string& file, const std::string& text, const Scan& scan,
                          Split split = Split::Allowed);

}  // namespace kerf::formats::dxf
