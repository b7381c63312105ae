// The turn-round of a chain (loop_planner.cpp): its two dead ends face opposite ways round
// the loop, so between them the blade must turn round once, in waste. Two arrangements
// compete, both ending in the same dead end (the one cut last, where the cut may end):
// - middle first: the middle, the dead end at its far end, backing out of it, then the
//   turn-round to the other dead end (the paper's order);
// - dead end first: that far dead end begun up to 2 Rmin before its junction (a lead), the
//   turn-round from inside it back to where it began, now facing the other way, then the
//   middle and the other dead end. On the cardioid this turns round in the open waste
//   outside one side of the notch instead of crossing from one side to the other.
// Here: the cost of each, estimated with the links the cut will make. Not here: cutting.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "planner/chains.hpp"
#include "planner/loop_cutter.hpp"

namespace kerf::planner {

// Backing up along `kerf` (samples just cut in direction dir, the blade at the last) to
// position back_to, then one Dubins path in waste to the goal.
struct TurnRound {
  double cost = 0.0;  // back-up plus link (mm)
  size_t back_to = 0;
};

// The cheapest such turn-round, back-up points as a link's (LoopCutter::link_backing_up).
std::optional<TurnRound> cheapest_turn_round(const LoopCutter& cut, const std::vector<size_t>& kerf, int dir,
                                             const geometry::Pose& goal);

// The dead end at the far end of chain c's middle (cut in direction dir) begun at position
// `q` of c.seq, within its middle: the tail with the middle's samples from q put in front.
Tail lead_in(const Chain& c, int dir, size_t q);

// Dead end first: where the lead begins (position in c.seq) and how it turns round.
struct DeadEndFirst {
  size_t q = 0;
  Tail lead;
  TurnRound turn;
};

// Dead end first when its turn-round is shorter than the middle-first one, else nothing.
std::optional<DeadEndFirst> choose_dead_end_first(const LoopCutter& cut, const Chain& c, int dir);

}  // namespace kerf::planner
