#include "geometry/chain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// Uniform grid over piece ends; a query looks at the 3x3 cells around a point. The ends are
// sorted by cell (then id) into one array, and an open-addressing table maps a cell to its
// run: a node-based map of vectors cost two allocations per cell and a chain of cache misses
// per probe, most of chaining a 10^6-edge DXF sheet (docs/performance.md, Reading). Ends are
// visited in the same order as before (cells by dx, dy; ids ascending in a cell).
class EndIndex {
 public:
  // Ends 0 .. count-1, end i at point_of(i).
  template <class PointOf>
  EndIndex(double cell, size_t count, PointOf&& point_of) : cell_(cell) {
    entries_.reserve(count);
    for (size_t id = 0; id < count; ++id) {
      const Point p = point_of(id);
      entries_.push_back({key(cell_of(p.x), cell_of(p.y)), id});
    }
    std::sort(entries_.begin(), entries_.end());
    size_t cells = 0;
    for (size_t i = 0; i < entries_.size(); ++i)
      cells += i == 0 || entries_[i].first != entries_[i - 1].first;
    size_t slots = 16;
    while (slots < 2 * cells) slots *= 2;  // at most half full: short probe runs
    mask_ = slots - 1;
    table_.assign(slots, Slot{});
    for (size_t b = 0; b < entries_.size();) {
      size_t e = b + 1;
      while (e < entries_.size() && entries_[e].first == entries_[b].first) ++e;
      size_t i = slot_of(entries_[b].first);
      while (table_[i].end != 0) i = (i + 1) & mask_;
      table_[i] = {entries_[b].first, b, e};
      b = e;
    }
  }

  template <class Visit>
  void near(Point p, Visit&& visit) const {
    const int64_t cx = cell_of(p.x), cy = cell_of(p.y);
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) {
        const uint64_t k = key(cx + dx, cy + dy);
        for (size_t i = slot_of(k); table_[i].end != 0; i = (i + 1) & mask_) {
          if (table_[i].key != k) continue;
          for (size_t j = table_[i].begin; j < table_[i].end; ++j) visit(entries_[j].second);
          break;
        }
      }
  }

 private:
  struct Slot {
    uint64_t key = 0;
    size_t begin = 0, end = 0;  // end 0: empty
  };
  int64_t cell_of(double v) const { return static_cast<int64_t>(std::floor(v / cell_)); }
  static uint64_t key(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull) ^ static_cast<uint64_t>(y);
  }
  size_t slot_of(uint64_t k) const {
    return static_cast<size_t>((k * 0xD6E8FEB86659FD93ull) >> 32) & mask_;
  }
  double cell_;
  std::vector<std::pair<uint64_t, size_t>> entries_;  // (cell key, end id), sorted
  std::vector<Slot> table_;
  size_t mask_ = 0;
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
  auto end_point = [&](size_t end_id) {
    const Polyline& p = pieces[open[end_id / 2]].points;
    return end_id % 2 == 0 ? p.front() : p.back();
  };
  const EndIndex index(std::max(join_tol, 1e-9), 2 * open.size(), end_point);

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
    while (true) {
      const Point tail = chain.back();
      if (joined > 1 || chain.size() > 2) {
        if (distance(tail, chain.front()) <= join_tol) { closed = true; break; }
      }
      // Nearest unused end within tolerance.
      size_t best = SIZE_MAX;
      double best_d = join_tol;
      index.near(tail, [&](size_t id) {
        if (used[id / 2]) return;
        const double d = distance(end_point(id), tail);
        if (d <= best_d) { best_d = d; best = id; }
      });
      if (best == SIZE_MAX) {
        if (turned) break;
        turned = true;
        std::reverse(chain.begin(), chain.end());
        std::swap(front_origin, back_origin);
        continue;
      }
      used[best / 2] = true;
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
