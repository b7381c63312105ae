// The order of the chains of one loop (paper IV.E): which chain is cut when, and in which
// direction. Computed from where each chain starts, apart from cutting them: a chain is
// cut from its start and, its dead ends backed out of, ends where it started, so the blade
// is at the start of the chain it last cut.
// Not here: the order of loops and parts (section_planner.cpp), cutting (loop_planner.cpp).
#pragma once

#include <vector>

#include "geometry/types.hpp"

namespace kerf::planner {

// Where a chain may be started: forwards (along the loop) or backwards.
struct ChainStarts {
  bool reachable = false;
  geometry::Point forwards, backwards;
};

struct ChainVisit {
  size_t chain = 0;
  int dir = 1;  // +1: middle forwards, then tail b, then tail a; -1: tail a, then tail b
};

// Every reachable chain once: the first reachable one forwards, then greedily the start
// nearest where the blade is.
std::vector<ChainVisit> order_chains(const std::vector<ChainStarts>& chains);

}  // namespace kerf::planner
