// Makes sections (paper IV.C): samples a loop at uniform arc length, tests each sample
// against the closure with a 2*Rmin disc, estimates curvature, classifies O/C/I/S and groups
// neighbours with hysteresis. Not here: solving the sections or ordering them.
#pragma once

#include <vector>

#include "planner/config.hpp"
#include "planner/curve.hpp"
#include "planner/plan.hpp"
#include "planner/waste_map.hpp"

namespace kerf::planner {

struct Sample {
  double s = 0.0;
  geometry::Point p;
  // Headings: the curve's, or on edges shorter than the heading span a chord's (sections.cpp).
  double theta_in = 0.0;   // heading arriving (equals theta_out except at corners)
  double theta_out = 0.0;  // heading leaving
  double kappa = 0.0;      // signed mean curvature around the sample (1/mm)
  bool corner = false;
  bool on_closure = false;       // a 2*Rmin disc in reachable waste touches the curve here
  geometry::Point disc_centre;   // centre of that disc, when on_closure
  SectionType type = SectionType::O;
};

// The blade's pose at a sample leaving it along the loop (dir +1) or against it (dir -1).
geometry::Pose leaving_pose(const Sample& s, int dir);
// The pose arriving at it: the same except at a corner, which is arrived at along one edge.
geometry::Pose arriving_pose(const Sample& s, int dir);

struct LoopSections {
  std::vector<Sample> samples;
  // Runs of samples with one type: [first, last] indices, cyclic (last < first wraps).
  struct Run {
    size_t first = 0, last = 0;
    SectionType type = SectionType::O;
  };
  std::vector<Run> runs;
  double step = 0.0;
};

// `reachable_hint`: a point in the waste the cut starts from (a pilot hole inside a hole);
// for outer boundaries pass nullopt: the unbounded waste is where the cut starts.
LoopSections make_sections(const Curve& curve, const WasteMap& waste, const PlannerConfig& cfg,
                           bool is_hole);

double auto_step(const PlannerConfig& cfg, double perimeter);

}  // namespace kerf::planner
