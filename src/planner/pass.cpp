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
  // March along the circle while it stays in waste, remembering where it last came within
  // `cover` of a boundary: past that the circle cuts nothing.
  const double march = 1.0;
  double ext = 0.0, near = 0.0;
  while (ext < full.length) {
    const double next = std::min(ext + march, full.length);
    const Point p = pose_at(full, next).p;
    if (!waste.segment_in_waste(pose_at(full, ext).p, p)) break;
    ext = next;
    if (waste.clearance(p) <= cover) near = ext;
  }
  ext = near;
  return arc_from(at, k, ext);
}

}  // namespace kerf::planner
