#include "geometry/chain.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <sstream>
#include <utility>
#include <vector>

namespace kerf::geometry {
namespace {

std::string describe(const std::vector<OpenEnd>& ends) {
  std::ostringstream s;
  s.precision(6);
  s << "open chain: " << ends.size() << " end" << (ends.size() == 1 ? "" : "s")
    << " without a partner:";
  for (const OpenEnd& e : ends) s << " (" << e.at.x << ", " << e.at.y << ") mm [" << e.origin << "];";
  return s.str();
}

// Uniform grid over piece ends; a query looks at the 3x3 cells around an end. Each cell's ends
// are one run of an array, and an open-addressing table maps a cell to its run: a node-based
// map of vectors cost two allocations per cell and a chain of cache misses per probe, most of
// chaining a 10^6-edge DXF sheet (docs/performance.md, Reading). Ends are visited in the same
// order as before (cells by dx, dy; ids ascending in a cell).
//
// Chaining walks the drawing much as it was drawn, so the runs are laid out in the order of
// each cell's least end id and the query's own cell is found from the end, not the table; a
// filter of a bit per cell skips most of the eight neighbours, which are empty. Before this
// every query probed the table nine times at random, and the 10^6-LINE sheet's chaining took
// 0.78 s.
class EndIndex {
 public:
  // Ends 0 .. points.size()-1, end i at points[i]. No sort: cells are numbered as their least
  // end comes up, then the ends are counted into their cells' runs (the sorts of (cell, end)
  // pairs and of cells took 0.44 s of the sheet's chaining).
  EndIndex(double cell, std::vector<Point> points) : cell_(cell), points_(std::move(points)) {
    if (points_.size() >= std::numeric_limits<uint32_t>::max())
      throw std::length_error("chaining: too many piece ends");
    const auto count = static_cast<uint32_t>(points_.size());
    grow_table(count / 2);  // most ends share their cell with another
    run_of_.resize(count);
    std::vector<uint32_t> sizes;  // ends per cell
    uint64_t last_key = 0;
    uint32_t last_run = 0;
    for (uint32_t id = 0; id < count; ++id) {
      const uint64_t k = key_of(points_[id]);
      // A chain's ends come in pairs at one point: the end after is in the same cell.
      if (id == 0 || k != last_key) {
        last_key = k;
        last_run = run_of_key(k, static_cast<uint32_t>(sizes.size()));
        if (last_run == sizes.size()) sizes.push_back(0);
      }
      run_of_[id] = last_run;
      ++sizes[last_run];
    }
    runs_.resize(sizes.size());
    uint32_t begin = 0;
    for (size_t r = 0; r < sizes.size(); ++r) {
      runs_[r] = {begin, begin};
      begin += sizes[r];
    }
    ids_.resize(count);
    for (uint32_t id = 0; id < count; ++id) ids_[runs_[run_of_[id]].end++] = id;  // ascending in a run
    size_t bits = 64;
    while (bits < kFilterBitsPerCell * runs_.size()) bits *= 2;
    filter_shift_ = 64 - static_cast<unsigned>(std::countr_zero(bits));
    filter_.assign(bits / 64, 0);
    for (const Slot& slot : table_)
      if (slot.run != 0) {
        const size_t f = filter_bit(slot.key);
        filter_[f / 64] |= uint64_t{1} << (f % 64);
      }
  }

  Point at(size_t id) const { return points_[id]; }

  // Calls visit(id) for the ends in the 3x3 cells around end `from`.
  template <class Visit>
  void near_end(size_t from, Visit&& visit) const {
    const Point p = points_[from];
    const int64_t cx = cell_of(p.x), cy = cell_of(p.y);
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) {
        if (dx == 0 && dy == 0) {
          visit_run(run_of_[from], visit);
          continue;
        }
        const uint64_t k = key(cx + dx, cy + dy);
        const size_t f = filter_bit(k);
        if (!((filter_[f / 64] >> (f % 64)) & 1)) continue;  // an empty cell, for certain
        for (size_t i = slot_of(k); table_[i].run != 0; i = (i + 1) & mask_)
          if (table_[i].key == k) {
            visit_run(table_[i].run - 1, visit);
            break;
          }
      }
  }

 private:
  struct Run {
    uint32_t begin, end;
  };
  struct Slot {
    uint64_t key = 0;
    uint32_t run = 0;  // the run's index + 1; 0: empty
  };
  // The run of cell k, made `fresh` when the cell has none yet.
  uint32_t run_of_key(uint64_t k, uint32_t fresh) {
    size_t i = slot_of(k);
    for (; table_[i].run != 0; i = (i + 1) & mask_)
      if (table_[i].key == k) return table_[i].run - 1;
    table_[i] = {k, fresh + 1};
    if (2 * (fresh + 1) > table_.size()) grow_table(fresh + 1);
    return fresh;
  }
  // At least twice as many slots as `cells`, at most half full: short probe runs.
  void grow_table(size_t cells) {
    size_t slots = 16;
    while (slots < 2 * cells) slots *= 2;
    if (slots <= table_.size()) slots = 2 * table_.size();
    std::vector<Slot> old = std::exchange(table_, std::vector<Slot>(slots));
    mask_ = slots - 1;
    for (const Slot& slot : old)
      if (slot.run != 0) {
        size_t i = slot_of(slot.key);
        while (table_[i].run != 0) i = (i + 1) & mask_;
        table_[i] = slot;
      }
  }
  template <class Visit>
  void visit_run(uint32_t run, Visit& visit) const {
    for (uint32_t j = runs_[run].begin; j < runs_[run].end; ++j) visit(size_t{ids_[j]});
  }
  int64_t cell_of(double v) const { return static_cast<int64_t>(std::floor(v / cell_)); }
  uint64_t key_of(Point p) const { return key(cell_of(p.x), cell_of(p.y)); }
  static uint64_t key(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull) ^ static_cast<uint64_t>(y);
  }
  size_t slot_of(uint64_t k) const {
    return static_cast<size_t>((k * 0xD6E8FEB86659FD93ull) >> 32) & mask_;
  }
  // Another hash than slot_of's: a cell and its neighbours fall on unrelated bits.
  size_t filter_bit(uint64_t k) const {
    return static_cast<size_t>((k * 0xA24BAED4963EE407ull) >> filter_shift_);
  }

  // 8 bits a cell: 1 MiB for the sheet's 10^6 cells, and about 1 in 9 empty cells still probed.
  static constexpr size_t kFilterBitsPerCell = 8;
  double cell_;
  std::vector<Point> points_;      // by end id
  std::vector<uint32_t> ids_;      // end ids, a run per cell, ascending in it
  std::vector<uint32_t> run_of_;   // by end id: its cell's run
  std::vector<Run> runs_;          // a cell's, numbered in order of their least end id
  std::vector<Slot> table_;
  size_t mask_ = 0;
  std::vector<uint64_t> filter_;
  unsigned filter_shift_ = 0;
};

}  // namespace

OpenChainError::OpenChainError(std::vector<OpenEnd> ends)
    : std::runtime_error(describe(ends)), ends_(std::move(ends)) {}

OpenChainError open_chain_error(const std::vector<OpenChain>& open) {
  std::vector<OpenEnd> ends;
  for (const OpenChain& c : open) {
    ends.push_back(c.front);
    ends.push_back(c.back);
  }
  return OpenChainError(std::move(ends));
}

std::vector<SourceLoop> chain_pieces(std::vector<Piece> pieces, double join_tol) {
  Chains c = chain_pieces_keep_open(std::move(pieces), join_tol);
  if (!c.open.empty()) throw open_chain_error(c.open);
  return std::move(c.loops);
}

Chains chain_pieces_keep_open(std::vector<Piece> pieces, double join_tol) {
  Chains result;
  std::vector<SourceLoop>& loops = result.loops;
  std::vector<size_t> open;  // indices of pieces still to be chained
  for (size_t i = 0; i < pieces.size(); ++i) {
    Polyline& pts = pieces[i].points;
    if (pts.size() < 2) continue;
    if (pts.size() > 2 && distance(pts.front(), pts.back()) <= join_tol) {
      pts.pop_back();
      loops.push_back({std::move(pts), std::move(pieces[i].origin), pieces[i].fill, pieces[i].group});
    } else {
      open.push_back(i);
    }
  }

  // End id 2k is the start of open[k], 2k+1 its end.
  std::vector<Point> ends;
  ends.reserve(2 * open.size());
  for (size_t k : open) {
    ends.push_back(pieces[k].points.front());
    ends.push_back(pieces[k].points.back());
  }
  const EndIndex index(std::max(join_tol, 1e-9), std::move(ends));

  std::vector<bool> used(open.size(), false);
  for (size_t start = 0; start < open.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    const Piece& first = pieces[open[start]];
    Polyline chain = first.points;
    std::string origin = first.origin;
    std::string front_origin = first.origin, back_origin = first.origin;  // pieces at each end
    size_t joined = 1;
    bool closed = false;
    bool turned = false;  // an open chain is grown from both ends before it is reported
    size_t tail_end = 2 * start + 1;  // the end whose point is the chain's last
    while (true) {
      const Point tail = chain.back();
      if (joined > 1 || chain.size() > 2) {
        if (distance(tail, chain.front()) <= join_tol) { closed = true; break; }
      }
      // Nearest unused end within tolerance.
      size_t best = SIZE_MAX;
      double best_d = join_tol;
      index.near_end(tail_end, [&](size_t id) {
        if (used[id / 2]) return;
        const double d = distance(index.at(id), tail);
        if (d <= best_d) { best_d = d; best = id; }
      });
      if (best == SIZE_MAX) {
        if (turned) break;
        turned = true;
        tail_end = 2 * start;  // the first piece's start: joins so far were all at its end
        std::reverse(chain.begin(), chain.end());
        std::swap(front_origin, back_origin);
        continue;
      }
      used[best / 2] = true;
      tail_end = best ^ 1;  // the joined piece's other end
      ++joined;
      const Polyline& next = pieces[open[best / 2]].points;
      back_origin = pieces[open[best / 2]].origin;
      if (best % 2 == 0) chain.insert(chain.end(), next.begin() + 1, next.end());
      else chain.insert(chain.end(), next.rbegin() + 1, next.rend());
    }
    if (closed) {
      chain.pop_back();
      if (joined > 1) origin += " and " + std::to_string(joined - 1) + " more";
      loops.push_back({std::move(chain), std::move(origin)});
    } else {
      const OpenEnd front{chain.front(), front_origin}, back{chain.back(), back_origin};
      result.open.push_back({std::move(chain), front, back});
    }
  }
  return result;
}

}  // namespace kerf::geometry
