#include "planner/coverage.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/cgal/segment_tree.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

double covered_within(const PlannerConfig& cfg) { return tuning::kCoverageMeasured * cfg.coverage_tol; }

CoverageMask empty_mask(const Curve& curve, const PlannerConfig& cfg) {
  const double step = std::min(0.5 * cfg.coverage_tol, 0.25);
  const size_t m = std::max<size_t>(16, static_cast<size_t>(std::ceil(curve.length() / step)));
  CoverageMask mask;
  mask.step = curve.length() / static_cast<double>(m);
  mask.covered.assign(m, false);
  mask.at.resize(m);
  // The drawing itself, not the rounded model the planner steers by: a fillet at a reflex
  // vertex lies up to 0.125 mm into waste, and the promise is about the drawn curve.
  for (size_t k = 0; k < m; ++k) mask.at[k] = curve.drawn_point_at(mask.s_of(k));
  return mask;
}

}  // namespace

PathCoverage::PathCoverage(const std::vector<PathRun>& path, const PlannerConfig& cfg) : cfg_(cfg) {
  std::vector<geometry::cgal::Segment> segs;
  for (const PathRun& r : path)
    for (size_t i = 1; i < r.points.size(); ++i) segs.push_back({r.points[i - 1].pose.p, r.points[i].pose.p});
  tree_ = std::make_unique<geometry::cgal::SegmentTree>(std::move(segs));
}

PathCoverage::~PathCoverage() = default;

CoverageMask PathCoverage::mask(const Curve& curve) const {
  CoverageMask mask = empty_mask(curve, cfg_);
  if (tree_->empty()) return mask;
  const double tol = covered_within(cfg_);
  for (size_t k = 0; k < mask.covered.size(); ++k)
    mask.covered[k] = tree_->nearest(mask.at[k]).distance <= tol;
  return mask;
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
      if (geometry::distance(q, a + u * d) <= tol) {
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
