#include "planner/pass.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::planner {

DubinsSegment arc_from(const Pose& from, double kappa, double length) {
  DubinsSegment seg;
  seg.start = from;
  seg.length = length;
  if (kappa == 0.0) {
    seg.kind = SegmentKind::Straight;
  } else {
    seg.kind = kappa > 0 ? SegmentKind::Left : SegmentKind::Right;
    seg.radius = 1.0 / std::abs(kappa);
    seg.sweep = kappa * length;
    seg.centre = from.p + (1.0 / kappa) * Point{-std::sin(from.theta), std::cos(from.theta)};
  }
  seg.end = pose_at(seg, length);
  return seg;
}

DubinsPath as_path(const DubinsSegment& seg) {
  DubinsPath p;
  p.start = seg.start;
  p.end = seg.end;
  p.rho = seg.radius;
  p.lengths = {seg.length, 0.0, 0.0};
  p.length = seg.length;
  p.segments[0] = seg;
  p.segments[1].start = p.segments[1].end = seg.end;
  p.segments[2] = p.segments[1];
  return p;
}

DubinsSegment pass_beyond(const Pose& at, int side, const WasteMap& waste, double rmin, double cover) {
  const double k = side / rmin;  // bends towards the material, as the curve does
  const DubinsSegment full = arc_from(at, k, rmin);  // never more than a radian
  const double march = 1.0;
  double ext = 0.0;
  while (ext < full.length &&
         waste.segment_in_waste(pose_at(full, ext).p, pose_at(full, std::min(ext + march, full.length)).p))
    ext = std::min(ext + march, full.length);
  // Past where it last comes near the curve the circle cuts nothing.
  while (ext > 0 && waste.clearance(pose_at(full, ext).p) > cover) ext = std::max(0.0, ext - 0.25 * march);
  return arc_from(at, k, ext);
}

}  // namespace kerf::planner
