// What every section solver of one loop shares: the loop's samples, the blade's path so far,
// and the moves they all use (step along the curve, link to a pose, link after backing up
// along fresh kerf), plus the bookkeeping of which section was cut first and in which
// direction. Not here: any decision about what to cut (the solvers: c_section, i_section,
// s_section) or in which order (order.hpp).
//
// Use: LoopPlanner builds one LoopCutter per loop and hands it to each solver in turn;
// solvers append to path() through step_to/link/link_backing_up and call mark() for every
// section they start.
#pragma once

#include <optional>
#include <vector>

#include "planner/connect.hpp"
#include "planner/curve.hpp"
#include "planner/path_builder.hpp"
#include "planner/sections.hpp"

namespace kerf::planner {

struct LoopInput {
  int loop_id = 0;
  const Curve* curve = nullptr;
  const LoopSections* sections = nullptr;
  std::vector<int> sample_section;  // global section id of each sample
};

struct LoopBookkeeping {
  std::vector<Section>* sections = nullptr;
  std::vector<Link>* links = nullptr;
  int* next_order = nullptr;
};

// Which sections a link joins, for the plan's list of links.
struct LinkEnds {
  int from_section = -1, to_section = -1;
};

class LoopCutter {
 public:
  LoopCutter(const LoopInput& in, const PlannerConfig& cfg, const WasteMap& waste, const ConnectContext& ctx,
             PathBuilder& path, const LoopBookkeeping& book)
      : in_(in), cfg_(cfg), waste_(waste), ctx_(ctx), path_(path), book_(book) {}

  const Sample& sample(size_t k) const { return in_.sections->samples[k]; }
  const std::vector<Sample>& samples() const { return in_.sections->samples; }
  size_t size() const { return in_.sections->samples.size(); }
  double step() const { return in_.sections->step; }
  const LoopSections& sections() const { return *in_.sections; }
  const Curve& curve() const { return *in_.curve; }
  int section_of(size_t k) const { return in_.sample_section[k]; }
  geometry::Pose pose_of(size_t k, int dir) const { return leaving_pose(sample(k), dir); }
  const PlannerConfig& config() const { return cfg_; }
  const WasteMap& waste() const { return waste_; }
  const ConnectContext& context() const { return ctx_; }
  PathBuilder& path() { return path_; }
  // The blade is at `p`: position within 1e-6 mm, heading within 1e-6 rad (mod 2 pi).
  bool at(const geometry::Pose& p) const;

  // Gives `section` the next place in the cutting order, the first time it is cut.
  void mark(int section, int dir);
  // One step along the curve to sample k, heading dir.
  void step_to(size_t k, int dir);
  // Straight from where the blade is (no backing up); false if no link stays in waste.
  bool link(const geometry::Pose& to, MoveKind kind, int section);
  // A link that may first reverse along kerf just cut (`history`: ascending step indices of
  // a retraceable stretch ending where the blade is): a blade facing into a dead end, or
  // just past a touch, backs out along its own cut before it turns. `record`: the link is
  // listed in the plan, joining these sections.
  bool link_backing_up(const geometry::Pose& to, MoveKind kind, int section, std::optional<LinkEnds> record,
                       const std::vector<size_t>& history);
  // Backs up along everything pushed on the kerf stack since position `from` of it.
  void retrace_from(size_t from);

 private:
  const LoopInput& in_;
  const PlannerConfig& cfg_;
  const WasteMap& waste_;
  const ConnectContext& ctx_;
  PathBuilder& path_;
  const LoopBookkeeping& book_;
};

}  // namespace kerf::planner
