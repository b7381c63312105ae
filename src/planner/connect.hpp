// Links between the end of one piece of path and the start of the next (paper Algorithm 2,
// extended): direct, single Dubins (all six words, shortest first), double Dubins through the
// mirror point of a 2*Rmin reorientation disc, then a search over via poses in open waste.
// Every candidate is checked against the target with WasteMap. Not here: ordering.
#pragma once

#include <vector>

#include "planner/dubins.hpp"
#include "planner/leg_memo.hpp"
#include "planner/plan.hpp"
#include "planner/waste_map.hpp"

namespace kerf::planner {

struct Connection {
  bool ok = false;
  LinkKind kind = LinkKind::Direct;
  std::vector<DubinsPath> legs;    // empty for direct
  double length = 0.0;
};

struct ConnectContext {
  const WasteMap* waste = nullptr;
  double rmin = 0.0;
  // Poses in open waste a search may pass through (centres of reorientation discs).
  std::vector<geometry::Point> via_points;
  // Optional: legs already searched (filled by const searches; one plan, one thread).
  LegMemo* legs = nullptr;
};

enum class ConnectLevel {
  Single,  // direct or one Dubins path: cheap, for trying many starting poses
  Full,    // then double Dubins and the search
};

Connection connect(const geometry::Pose& from, const geometry::Pose& to, const ConnectContext& ctx,
                   ConnectLevel level = ConnectLevel::Full);

// Lower bound used to order candidates cheaply: the straight-line distance.
inline double connect_lower_bound(const geometry::Pose& a, const geometry::Pose& b) {
  return geometry::distance(a.p, b.p);
}

}  // namespace kerf::planner
