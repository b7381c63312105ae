// What the link search learnt about one pair of poses: the shortest Dubins word between
// them that stays in waste, or how far up the list of words it looked and found none.
// A failed link is tried again from the same blade pose towards the next touch or chain,
// and its search goes through the same via poses (docs/performance.md, noisy): the legs
// from the blade to them are asked for again within a few hundred queries. Direct-mapped by
// the poses' bits, so a slot holds the last pair filed there and memory stays fixed.
// Not here: the search (connect.cpp) or the waste test (waste_map.hpp).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "planner/dubins.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {

class LegMemo {
 public:
  struct Entry {
    std::array<uint64_t, 6> key{};
    bool used = false;
    bool found = false;
    DubinsSolution word;         // found: the first word of the list in waste
    double searched_below = 0;  // not found: every word shorter than this left the waste
  };

  LegMemo() : slots_(size_t{1} << tuning::kLegMemoBits) {}

  // The slot of (a, b): `fresh` when it held another pair (then it is cleared for this one).
  Entry& slot(const Pose& a, const Pose& b, bool& fresh) {
    const std::array<uint64_t, 6> k{bits(a.p.x), bits(a.p.y), bits(a.theta), bits(b.p.x), bits(b.p.y), bits(b.theta)};
    uint64_t h = 0;
    for (uint64_t v : k) h = (h ^ v) * 0x9E3779B97F4A7C15ull;
    Entry& e = slots_[h >> (64 - tuning::kLegMemoBits)];
    fresh = !(e.used && e.key == k);
    if (fresh) e = Entry{k, true, false, {}, 0.0};
    return e;
  }

 private:
  static uint64_t bits(double v) { return std::bit_cast<uint64_t>(v); }
  std::vector<Entry> slots_;
};

}  // namespace kerf::planner
