// Bounds on a depth field (the waste map's signed distance to the target) from a lazily
// filled hierarchy of square cells, each holding the exact depth at its centre. A distance
// is 1-Lipschitz, so at q the depth lies within |q - c| of the centre c's: a probe far from
// the boundary, against the cell it falls in, is decided without a nearest-edge query.
// And a memo of the last exact depths by point, for the points probed again and again (the
// ends of every link candidate from one pose, a remedy's start): the same value, no query.
// Not here: the depth itself (waste_map.hpp) or what a probe means.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry/types.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {

class DepthGrid {
 public:
  struct Bound {
    double lo = -INFINITY, hi = INFINITY;  // lo <= depth(q) <= hi
  };

  // Bounds on the depth at q, from the coarsest level at which they leave out
  // [below, above] (then the caller needs no exact depth), or from the finest level.
  // `exact(p)` computes the depth at p; it is called once per cell, when the cell is first
  // used.
  template <class Exact>
  Bound bound(geometry::Point q, double below, double above, Exact&& exact) {
    Bound b;
    for (size_t level = 0; level < kLevels; ++level) {
      const double h = tuning::kDepthCellsMm[level];
      const double fx = std::floor(q.x / h), fy = std::floor(q.y / h);
      if (!(std::abs(fx) < kMaxIndex && std::abs(fy) < kMaxIndex)) return Bound{};
      const geometry::Point c{(fx + 0.5) * h, (fy + 0.5) * h};
      const uint64_t key = (static_cast<uint64_t>(static_cast<int64_t>(fx) + kMaxIndex) << 32) |
                           static_cast<uint64_t>(static_cast<int64_t>(fy) + kMaxIndex);
      const double* known = cells_[level].find(key);
      const double centre = known ? *known : cells_[level].insert(key, exact(c));
      // |q - c| without hypot's care for overflow (coordinates are mm): within an ulp or two,
      // far inside the margins the callers leave round a threshold.
      const double dx = q.x - c.x, dy = q.y - c.y;
      const double r = std::sqrt(dx * dx + dy * dy);
      b = {centre - r, centre + r};
      if (b.hi < below || b.lo > above) return b;
    }
    return b;
  }

 private:
  static constexpr size_t kLevels = std::size(tuning::kDepthCellsMm);
  static constexpr double kMaxIndex = 2147483648.0;  // 2^31: the index fits 32 bits
  // Cell centres' depths by key (never 0: both indices are offset by kMaxIndex and above
  // -kMaxIndex), open addressing with linear probing, at most half full.
  class Cells {
   public:
    const double* find(uint64_t key) const {
      if (keys_.empty()) return nullptr;
      for (size_t i = slot(key);; i = (i + 1) & mask_) {
        if (keys_[i] == key) return &values_[i];
        if (keys_[i] == 0) return nullptr;
      }
    }
    // Files a key find() did not find.
    double insert(uint64_t key, double value) {
      if (2 * (count_ + 1) > keys_.size()) grow();
      size_t i = slot(key);
      while (keys_[i] != 0) i = (i + 1) & mask_;
      keys_[i] = key;
      values_[i] = value;
      ++count_;
      return value;
    }

   private:
    size_t slot(uint64_t key) const { return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_); }
    void grow() {
      std::vector<uint64_t> keys = std::move(keys_);
      std::vector<double> values = std::move(values_);
      const size_t size = keys.empty() ? kFirstSlots : 2 * keys.size();
      keys_.assign(size, 0);
      values_.assign(size, 0.0);
      mask_ = size - 1;
      shift_ = 64 - std::countr_zero(size);
      count_ = 0;
      for (size_t i = 0; i < keys.size(); ++i)
        if (keys[i] != 0) insert(keys[i], values[i]);
    }
    // Slots at the first insert (16 KB; doubled whenever half full). Speed only.
    static constexpr size_t kFirstSlots = 1024;
    std::vector<uint64_t> keys_;
    std::vector<double> values_;
    size_t mask_ = 0, count_ = 0;
    int shift_ = 64;
  };
  std::array<Cells, kLevels> cells_;
};

// Exact depths of recently probed points, direct-mapped by the point's bits.
class DepthMemo {
 public:
  template <class Exact>
  double get(geometry::Point q, Exact&& exact) {
    Entry& e = slot(q);
    if (!holds(e, q)) e = {std::bit_cast<uint64_t>(q.x), std::bit_cast<uint64_t>(q.y), exact(q), true};
    return e.depth;
  }
  // The stored depth at q, if any.
  const double* find(geometry::Point q) {
    const Entry& e = slot(q);
    return holds(e, q) ? &e.depth : nullptr;
  }

 private:
  struct Entry {
    uint64_t x = 0, y = 0;
    double depth = 0.0;
    bool used = false;
  };
  Entry& slot(geometry::Point q) {
    const uint64_t x = std::bit_cast<uint64_t>(q.x), y = std::bit_cast<uint64_t>(q.y);
    return slots_[((x * 0x9E3779B97F4A7C15ull) ^ (y * 0xC2B2AE3D27D4EB4Full)) >> (64 - kBits)];
  }
  static bool holds(const Entry& e, geometry::Point q) {
    return e.used && e.x == std::bit_cast<uint64_t>(q.x) && e.y == std::bit_cast<uint64_t>(q.y);
  }
  static constexpr int kBits = tuning::kDepthMemoBits;
  std::array<Entry, size_t{1} << kBits> slots_{};
};

}  // namespace kerf::planner
