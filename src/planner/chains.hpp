// A loop with S sections falls apart into chains: maximal stretches without S samples, one
// between each S run and the next. A chain is reachable when it holds an on-closure sample;
// its middle (first to last on-closure sample) is followed, and the stretches beyond it on
// either side are dead ends (tails) the blade enters and backs out of, with the S branches
// hung on them.
// Not here: choosing branches (s_section.hpp), cutting (i_section.hpp), order (order.hpp).
#pragma once

#include <vector>

#include "planner/i_section.hpp"
#include "planner/sections.hpp"

namespace kerf::planner {

struct Chain {
  std::vector<size_t> seq;  // forward along the loop, from after one S run to before the next
  bool reachable = false;
  size_t ja = 0, jb = 0;    // positions in seq of the first and last on-closure samples
  Tail tail_a, tail_b;      // tail_a runs backwards from ja, tail_b forwards from jb
};

struct LoopChains {
  std::vector<LoopSections::Run> s_runs;
  std::vector<Chain> chains;  // chains[i] lies between s_runs[i] and s_runs[i + 1]
};

// The chains of a loop that has at least one S run. Tails start up to `extend` mm before
// their junction, into the middle (never across a C sample), so branches can leave from
// there: a cusp is reached from far out.
LoopChains make_chains(const LoopSections& sections, double extend);

// Trims each tail to its junction or to the first pose a branch leaves from, whichever
// comes first, and shortens the middle to meet it.
void trim_tails(std::vector<Chain>& chains);

}  // namespace kerf::planner
