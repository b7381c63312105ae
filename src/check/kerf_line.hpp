// Internal to kerf_check: the checker's own kerf offset. The target curve L of check (5) is
// where the blade's centre must run: half the kerf into the waste from the drawing. The
// checker finds it here, from its own segment grid, and never from geometry/offset (the
// planner's), so that a wrong offset in the planner cannot pass unseen.
//
// How: every edge of every loop moves by `offset` along its waste-side normal (material lies
// left of every loop, so the waste is on the right), with an arc of radius `offset` round each
// vertex where the loop turns left (the waste wraps round it); where it turns right the moved
// edges are trimmed to where they meet. That raw curve is sampled at most `step` apart; a
// sample nearer the drawing than `offset` (less a float slack) is not on L: it lies where moved
// edges further apart overlap, or where a feature is narrower than the kerf.
// It does NOT build L as polygons or repair its topology: check (5) needs samples only.
#pragma once

#include <vector>

#include "check/material.hpp"
#include "geometry/outline.hpp"

namespace kerf::check::detail {

struct KerfLineSample {
  Point p;
  double weight = 0.0;  // length of L the sample stands for, mm
};

// L of each loop of `target` (in order, the samples in the loop's direction), without the
// samples that are not on it. `material` is the same drawing's. offset 0 gives samples of the
// drawing itself.
std::vector<std::vector<KerfLineSample>> kerf_line(const geometry::Outline& target, const Material& material,
                                                   double offset, double step);

}  // namespace kerf::check::detail
