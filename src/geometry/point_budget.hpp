// How many points one drawing's curves and lines may flatten to, counted as they are flattened
// (before the points are stored), so that a small file of huge curves at a fine chord tolerance
// is refused before it costs memory. Every reader (DXF, SVG, meshes) keeps one PointBudget per
// file and passes it down to the flatten functions (flatten.hpp) and its own straight runs.
// It does NOT name the file or the element: the reader catches PointLimitError and does.
#pragma once

#include <cstddef>
#include <stdexcept>

namespace kerf::geometry {

// The points of one drawing, summed over every curve, line and `use` or INSERT copy: what the
// region stage after the readers (resolve_loops' exact CGAL arrangement) can afford. It costs
// about 0.8 KB and 6 us of CPU a point for smooth loops, twice the CPU where curves cross
// themselves many times (docs/formats.md, Limits, measured with tests/bench's smooth drawings and
// tests/bad/svg/huge_cubics.svg): at this limit about 1.2 GB and 10 s for smooth loops and
// 1.6 GB for crossing ones, while the 10^6-vertex drawings the bench reads keep half again as
// much room. Pinned by tests/bad/svg/huge_cubics.svg, tests/bad/dxf/huge_circle.dxf and
// tests/formats/limits_test.cpp.
constexpr size_t kMaxDrawingPoints = 1'500'000;

// The budget ran out. what(): "the drawing flattens to more than N points at this chord
// tolerance (kerf's limit)"; the reader adds the file and the element.
class PointLimitError : public std::runtime_error {
 public:
  explicit PointLimitError(size_t limit);
  size_t limit() const { return limit_; }

 private:
  size_t limit_;
};

// A count of points against a limit; one per drawing read, passed by reference.
class PointBudget {
 public:
  explicit PointBudget(size_t limit = kMaxDrawingPoints) : limit_(limit) {}

  // Counts n more points, or throws PointLimitError when the total would pass the limit.
  // A double, because a count computed from a tolerance can be huge, infinite or NaN (refused).
  void take(double n);

  // Whether n more points would fit: for a refusal before costly work, from an estimate.
  bool fits(double n) const { return n >= 0 && n <= static_cast<double>(limit_ - used_); }

  size_t used() const { return used_; }
  size_t limit() const { return limit_; }

 private:
  size_t limit_;
  size_t used_ = 0;
};

}  // namespace kerf::geometry
