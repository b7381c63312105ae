// Thinning time series for display: keep the fewest rows such that linear interpolation in
// time between kept rows stays within a tolerance of every dropped row, channel by channel.
// Rows the caller marks as forced (where a trajectory's kind, direction, section or cut
// changes) are always kept. It does NOT resample: kept rows are original rows, unchanged.
#pragma once

#include <cstddef>
#include <vector>

namespace kerf::view {

// One column to honour: its values (one per row) and how far interpolation may stray.
struct Channel {
  const std::vector<double>* values = nullptr;
  double tolerance = 0.0;  // in the column's unit
};

// Indices of the rows to keep, ascending; always the first and the last row. `t` is the time
// column (non-decreasing), `forced[i]` true keeps row i. Every channel must have t.size()
// values. Douglas-Peucker on each stretch between forced rows, with the error of a dropped row
// measured at its own time (so a change of speed along a straight line is kept too).
std::vector<size_t> decimate(const std::vector<double>& t, const std::vector<Channel>& channels,
                             const std::vector<bool>& forced);

}  // namespace kerf::view
