#include "planner/primitive_reach.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

// Driven backwards, a left arc into a pose is a right arc out of the pose turned round (the
// same centre), and a right arc a left one.
SegmentKind reversed(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::Left: return SegmentKind::Right;
    case SegmentKind::Right: return SegmentKind::Left;
    case SegmentKind::Straight: return SegmentKind::Straight;
  }
  return kind;
}

// Skips stay this far inside the distance that no deep point can lie within: far above the
// rounding of the points and depths.
constexpr double kSkipShrink = 1.0 - 1e-9;

}  // namespace

PrimitiveReach::PrimitiveReach(const WasteMap& waste, Pose pose, double rho, End end)
    : waste_(waste), pose_(pose), rho_(rho), end_(end), level_(tuning::kReachDepthTols * waste.tolerance()) {
  if (end == End::Goal) pose_.theta += std::numbers::pi;
  sn_ = std::sin(pose_.theta);
  cs_ = std::cos(pose_.theta);
  // Each primitive as a segment as long as the span: no sample lies farther.
  for (const SegmentKind kind : {SegmentKind::Left, SegmentKind::Right, SegmentKind::Straight}) {
    DubinsSegment& seg = primitives_[static_cast<size_t>(kind)];
    seg.kind = kind;
    seg.length = tuning::kReachSpanMm;
    seg.start = pose_;
    if (kind == SegmentKind::Straight) continue;
    const double sigma = kind == SegmentKind::Left ? 1.0 : -1.0;
    seg.radius = rho;
    seg.sweep = sigma * tuning::kReachSpanMm / rho;
  }
}

bool PrimitiveReach::leaves(const DubinsSolution& solution) {
  const size_t i = end_ == End::Start ? 0 : 2;
  return leaves(segment_kind(solution.word, i), rho_ * solution.normalized[i]);
}

bool PrimitiveReach::leaves(SegmentKind kind, double length) {
  if (end_ == End::Goal) kind = reversed(kind);
  Ray& ray = rays_[static_cast<size_t>(kind)];
  const double span = std::min(length, tuning::kReachSpanMm);
  while (ray.out == INFINITY && ray.next <= span) {
    const double u = ray.next;
    const WasteMap::DepthBounds d = waste_.depth_bounds(point_at(kind, u), level_);
    if (d.lo > level_) {
      ray.out = u;
      break;
    }
    // No point within level - depth of this one is deeper than the level (depth changes no
    // faster than distance, and arc length is never shorter than distance).
    ray.next = u + std::max(tuning::kReachStepMm, (level_ - d.hi) * kSkipShrink);
  }
  return length >= ray.out;
}

Point PrimitiveReach::point_at(SegmentKind kind, double u) const {
  return pose_at(primitives_[static_cast<size_t>(kind)], u, sn_, cs_).p;
}

}  // namespace kerf::planner
