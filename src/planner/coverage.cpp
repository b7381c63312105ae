#include "planner/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "geometry/cgal/segment_tree.hpp"
#include "geometry/invariant.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;

double covered_within(const PlannerConfig& cfg) { return tuning::kCoverageMeasured * cfg.coverage_tol; }

CoverageMask empty_mask(const Curve& curve, const PlannerConfig& cfg) {
  const double step = std::min(0.5 * cfg.coverage_tol, 0.25);
  const size_t m = std::max<size_t>(16, static_cast<size_t>(std::ceil(curve.length() / step)));
  CoverageMask mask;
  mask.step = curve.length() / static_cast<double>(m);
  mask.covered.assign(m, false);
  // The drawing itself, not the rounded model the planner steers by: a fillet at a reflex
  // vertex lies up to 0.125 mm into waste, and the promise is about the drawn curve.
  mask.at = curve.drawn_points(mask.step, m);
  return mask;
}

// A sample decided by the grid is this far (mm) from the tolerance: far beyond the rounding
// of a point-segment distance, so the nearest-segment query would decide it the same way.
constexpr double kDecidedMm = 1e-7;
// Segments are filed in every cell their box, grown by the tolerance and this, meets.
constexpr double kFiledBeyondMm = 1e-6;
// What a sample the grid found uncovered leaves to the next: moving by d, no segment of the cell
// comes nearer than by d, so while the samples stay in the cell and have moved less than
// (nearest - tol - kDecidedMm) in all, each is uncovered as a scan of the cell would say.
// Each step also gives up this much for the rounding of the distances (about 1e-12 mm).
constexpr double kSlackPerStepMm = 1e-9;
// Cell indices must fit 32 bits each; a path beyond that is left to the tree.
constexpr double kMaxIndex = 2147483647.0;

double segment_distance(Point q, const geometry::cgal::Segment& s) {
  const Point d = s.b - s.a;
  const double len2 = geometry::dot(d, d);
  const double u = len2 > 0 ? std::clamp(geometry::dot(q - s.a, d) / len2, 0.0, 1.0) : 0.0;
  return geometry::distance(q, s.a + u * d);
}

uint64_t cell_key(double fx, double fy) {
  return (static_cast<uint64_t>(static_cast<int64_t>(fx) + 2147483648LL) << 32) |
         static_cast<uint64_t>(static_cast<int64_t>(fy) + 2147483648LL);
}

}  // namespace

PathCoverage::PathCoverage(const std::vector<PathRun>& path, const PlannerConfig& cfg) : cfg_(cfg) {
  for (const PathRun& r : path)
    for (size_t i = 1; i < r.points.size(); ++i) segs_.push_back({r.points[i - 1].pose.p, r.points[i].pose.p});
  const double grow = covered_within(cfg_) + kFiledBeyondMm;
  cell_ = tuning::kCoverageCellsPerTol * covered_within(cfg_);
  gridded_ = cell_ > 0 && segs_.size() < (size_t{1} << 32);
  double length = 0.0;
  for (const geometry::cgal::Segment& s : segs_) length += geometry::distance(s.a, s.b);
  if (gridded_ && length / cell_ < 1e8) buckets_.reserve(4 * (segs_.size() + static_cast<size_t>(length / cell_)));
  // A long segment is filed piece by piece, each piece at most a cell long, so a diagonal
  // link fills the cells along it, not its whole bounding box.
  for (uint32_t i = 0; gridded_ && i < segs_.size(); ++i) {
    const geometry::cgal::Segment& s = segs_[i];
    const double pieces = std::max(1.0, std::ceil(geometry::distance(s.a, s.b) / cell_));
    if (!(pieces < kMaxIndex)) gridded_ = false;
    for (double j = 0; gridded_ && j < pieces; ++j) {
      const Point a = s.a + (j / pieces) * (s.b - s.a), b = j + 1 < pieces ? s.a + ((j + 1) / pieces) * (s.b - s.a) : s.b;
      gridded_ = file(i, a, b, grow);
    }
  }
  if (!gridded_ || buckets_.size() >= (size_t{1} << 31)) {
    gridded_ = false;
    buckets_ = {};
    return;
  }
  // A hash table laid out flat: the buckets counted into slots, then placed slot by slot
  // (linear time, where sorting them was a tenth of the gear's planning).
  size_t slots = 1;
  while (slots < buckets_.size()) slots *= 2;
  slot_mask_ = slots - 1;
  slot_start_.assign(slots + 1, 0);
  for (const Bucket& b : buckets_) ++slot_start_[slot_of(b.cell) + 1];
  for (size_t h = 0; h < slots; ++h) slot_start_[h + 1] += slot_start_[h];
  std::vector<Bucket> placed(buckets_.size());
  std::vector<uint32_t> next(slot_start_.begin(), slot_start_.end() - 1);
  for (const Bucket& b : buckets_) placed[next[slot_of(b.cell)]++] = b;
  buckets_ = std::move(placed);
}

size_t PathCoverage::slot_of(uint64_t cell) const {
  return static_cast<size_t>((cell * 0x9E3779B97F4A7C15ull) >> 17) & slot_mask_;
}

PathCoverage::~PathCoverage() = default;

bool PathCoverage::file(uint32_t segment, Point a, Point b, double grow) {
  const double x0 = std::floor((std::min(a.x, b.x) - grow) / cell_), x1 = std::floor((std::max(a.x, b.x) + grow) / cell_);
  const double y0 = std::floor((std::min(a.y, b.y) - grow) / cell_), y1 = std::floor((std::max(a.y, b.y) + grow) / cell_);
  if (!(std::abs(x0) < kMaxIndex && std::abs(x1) < kMaxIndex && std::abs(y0) < kMaxIndex && std::abs(y1) < kMaxIndex))
    return false;
  for (double fx = x0; fx <= x1; ++fx)
    for (double fy = y0; fy <= y1; ++fy) buckets_.push_back({cell_key(fx, fy), segment});
  return true;
}

bool PathCoverage::exactly_covered(Point q, double tol) const {
  std::call_once(tree_built_, [this] { tree_ = std::make_unique<geometry::cgal::SegmentTree>(segs_); });
  return tree_->nearest(q).distance <= tol;
}

// Case analysis of one sample against the grid:
//  - off the grid (indices beyond 32 bits): the tree decides;
//  - a segment of the cell within tol - kDecidedMm: covered (the segment that covered the
//    sample before is tried first: the next sample is usually near it too);
//  - every segment of the cell beyond tol + kDecidedMm: uncovered, and `scan.clear` says by
//    how much, for the samples after it;
//  - else, within rounding of tol: the tree decides.
std::optional<uint64_t> PathCoverage::cell_at(Point q) const {
  const double fx = std::floor(q.x / cell_), fy = std::floor(q.y / cell_);
  if (!(std::abs(fx) < kMaxIndex && std::abs(fy) < kMaxIndex)) return std::nullopt;
  return cell_key(fx, fy);
}

PathCoverage::Scan PathCoverage::scan(Point q, double tol, uint32_t hint) const {
  Scan out;
  const std::optional<uint64_t> cell = cell_at(q);
  if (!cell) {
    out.covered = exactly_covered(q, tol);
    return out;
  }
  out.cell = *cell;
  if (hint < segs_.size() && segment_distance(q, segs_[hint]) <= tol - kDecidedMm) {
    out.covered = true;
    out.hit = hint;
    return out;
  }
  const size_t h = slot_of(out.cell);
  double nearest = INFINITY;
  for (uint32_t i = slot_start_[h]; i < slot_start_[h + 1]; ++i) {
    if (buckets_[i].cell != out.cell) continue;  // another cell in the same slot
    nearest = std::min(nearest, segment_distance(q, segs_[buckets_[i].segment]));
    if (nearest <= tol - kDecidedMm) {
      out.covered = true;
      out.hit = buckets_[i].segment;
      return out;
    }
  }
  if (nearest > tol + kDecidedMm) {
    out.clear = nearest - tol - kDecidedMm;  // no segment in the cell is within tol
    return out;
  }
  out.covered = exactly_covered(q, tol);
  return out;
}

CoverageMask PathCoverage::mask(const Curve& curve) const {
  CoverageMask mask = empty_mask(curve, cfg_);
  if (segs_.empty()) return mask;
  const double tol = covered_within(cfg_);
  if (!gridded_) {
    for (size_t k = 0; k < mask.covered.size(); ++k) mask.covered[k] = exactly_covered(mask.at[k], tol);
    return mask;
  }
  Scan last;
  for (size_t k = 0; k < mask.covered.size(); ++k) {
    const Point q = mask.at[k];
    if (last.clear > 0) {  // the sample before was found uncovered by the grid
      last.clear -= geometry::distance(q, mask.at[k - 1]) + kSlackPerStepMm;
      if (last.clear > 0 && cell_at(q) == last.cell) continue;  // uncovered, as the scan would say
    }
    last = scan(q, tol, last.hit);
    mask.covered[k] = last.covered;
  }
  if constexpr (kInvariantsOn) validate_mask(mask, tol);
  return mask;
}

void PathCoverage::validate_mask(const CoverageMask& mask, double tol) const {
  for (size_t k = 0; k < mask.covered.size(); ++k)
    KERF_ASSERT(mask.covered[k] == scan(mask.at[k], tol, UINT32_MAX).covered, "coverage sample skipped wrongly");
}

CoverageMask coverage_mask(const std::vector<PathRun>& path, const Curve& curve, const PlannerConfig& cfg) {
  return PathCoverage(path, cfg).mask(curve);
}

std::vector<size_t> near_polyline(const std::vector<geometry::Point>& targets,
                                  const std::vector<geometry::Point>& pts, double tol) {
  std::vector<size_t> out;
  if (pts.empty()) return out;
  geometry::BBox box;
  for (geometry::Point p : pts) box.add(p);
  for (size_t k = 0; k < targets.size(); ++k) {
    const geometry::Point q = targets[k];
    if (q.x < box.xmin - tol || q.x > box.xmax + tol || q.y < box.ymin - tol || q.y > box.ymax + tol) continue;
    for (size_t j = 0; j < pts.size(); ++j) {
      const geometry::Point a = pts[j], d = (j + 1 < pts.size() ? pts[j + 1] : a) - a;
      const double len2 = geometry::dot(d, d);
      const double u = len2 > 0 ? std::clamp(geometry::dot(q - a, d) / len2, 0.0, 1.0) : 0.0;
      // The squared distance decides away from tol (its rounding is far below the margin),
      // the hypot near it: the same answer as the hypot alone, without most of them.
      const geometry::Point e = q - (a + u * d);
      const double e2 = geometry::dot(e, e), tol2 = tol * tol;
      if (e2 > tol2 * (1.0 + 1e-9)) continue;
      if (e2 < tol2 * (1.0 - 1e-9) || geometry::distance(q, a + u * d) <= tol) {
        out.push_back(k);
        break;
      }
    }
  }
  return out;
}

std::vector<Stretch> uncovered_stretches(const std::vector<bool>& covered) {
  const size_t m = covered.size();
  const auto first_cut = std::find(covered.begin(), covered.end(), true);
  if (first_cut == covered.end()) return m == 0 ? std::vector<Stretch>{} : std::vector<Stretch>{{0, m}};
  std::vector<Stretch> out;
  const size_t start = static_cast<size_t>(first_cut - covered.begin());
  for (size_t i = 0; i < m;) {
    const size_t a = (start + i) % m;
    if (covered[a]) {
      ++i;
      continue;
    }
    size_t cnt = 0;
    while (cnt < m && !covered[(a + cnt) % m]) ++cnt;
    out.push_back({a, cnt});
    i += cnt;
  }
  return out;
}

size_t mark_covered(CoverageMask& mask, const std::vector<geometry::Point>& pts, const PlannerConfig& cfg) {
  size_t marked = 0;
  for (size_t k : near_polyline(mask.at, pts, covered_within(cfg)))
    if (!mask.covered[k]) {
      mask.covered[k] = true;
      ++marked;
    }
  return marked;
}

}  // namespace kerf::planner
