// The section planner (paper Algorithm 1, made precise in docs/design.md): one entry point
// from an Outline to a Plan. setup (the constructor takes the config) -> solve -> status.
// Not here: reading drawings, timing (src/timing), writing files (exporters/).
#pragma once

#include "geometry/outline.hpp"
#include "planner/config.hpp"
#include "planner/plan.hpp"

namespace kerf::planner {

class SectionPlanner {
 public:
  explicit SectionPlanner(PlannerConfig config);

  // Plans every loop of every part: holes (each from a pilot hole inside it) before their
  // part's outer boundary, parts in a short-travel order. Stretches no path reaches are
  // reported in Plan::unreachable with a remedy, and the status says Incomplete.
  // Throws std::invalid_argument for a bad config and geometry::GeometryError when the
  // kerf offset changes the drawing's topology.
  Plan solve(const geometry::Outline& drawing) const;

  const PlannerConfig& config() const { return config_; }

 private:
  PlannerConfig config_;
};

}  // namespace kerf::planner
