// I sections (paper IV.D) and the dead ends they form: inside the closure, so the blade
// cannot turn there. It enters from the end on the closure, follows the curve to the far
// end (cutting the S branches that leave from it on the way) and reverses out along the
// same kerf to where it came in.
// Not here: choosing the branches (s_section.hpp) or where a dead end starts (chains.hpp).
#pragma once

#include <map>
#include <vector>

#include "planner/s_section.hpp"

namespace kerf::planner {

// A dead end: samples from the last on-closure one (the junction) into the curve next to an
// S run, followed in direction `dir`, with the S branches hung on its samples.
struct Tail {
  std::vector<size_t> samples;  // from where the tail starts towards the S run
  int dir = 1;
  size_t junction = 0;          // position in `samples` of the last on-closure sample
  std::map<size_t, std::vector<Branch>> branches;  // by position in `samples`
  // The poses branches may leave from, in order.
  BranchAnchor anchor(const LoopCutter& cut) const;
};

// How the blade leaves a dead end once its branches are cut.
enum class DeadEndExit {
  BackOut,  // back out to where it was entered
  Stay,     // stay at the far end: the next link backs up as far as suits it
};

// Links to the tail's first pose (if the blade is not there), follows it with its branches
// and (BackOut) backs out to that pose. The branch that ends farthest along the kerf from the
// tail's start is cut last, after the tail's far end, so that a cut ending here drops the
// longest retrace. With Stay, the branches are cut in place and the blade stays at the far
// end, the tail on the kerf stack. False (and nothing cut) when the link in cannot be made.
bool cut_i_section(LoopCutter& cut, const Tail& tail, DeadEndExit exit = DeadEndExit::BackOut);

}  // namespace kerf::planner
