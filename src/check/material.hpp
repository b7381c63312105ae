// Internal to kerf_check: the drawing's material (inside an odd number of loops) for check
// (4), from the checker's own segment grid: an even-odd ray test, the side of the boundary
// seen from a point's nearest boundary point, and the distance to the boundary.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "check/segment_grid.hpp"
#include "geometry/outline.hpp"
#include "geometry/ring.hpp"

namespace kerf::check::detail {

// Material: inside an odd number of loops (outer boundaries are even depth, holes odd).
// Build it once from the drawing; then ask inside_by_ray(p), or inside_by_nearest(q, hit) with
// a hit from grid().nearest(q, r), or distance_up_to(q, from, cap).
class Material {
 public:
  explicit Material(const geometry::Outline& o);

  const SegmentGrid& grid() const { return grid_; }
  bool empty() const { return grid_.empty(); }

  // Even-odd ray test to +x (boundary points may go either way).
  bool inside_by_ray(Point p) const;

  // Which side of the boundary q is on, given its nearest boundary point: the open segment
  // from q to that point meets no boundary, so the side is that of the boundary's local
  // wedge there (material lies left of every loop).
  bool inside_by_nearest(Point q, const SegmentHit& h) const;

  // Distance from q to the boundary, searching out to `cap`; cap if nothing nearer.
  double distance_up_to(Point q, double from, double cap) const;

 private:
  size_t band(double y) const {
    const double b = std::floor((y - box_.ymin) / band_h_);
    return static_cast<size_t>(std::clamp(b, 0.0, static_cast<double>(nbands_ - 1)));
  }

  SegmentGrid grid_;
  std::vector<size_t> prev_, next_;
  geometry::BBox box_;
  size_t nbands_ = 1;
  double band_h_ = 1.0;
  std::vector<size_t> band_start_, band_items_;
};

}  // namespace kerf::check::detail
