#include "planner/closure.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;

Point right_normal(double theta) { return {std::sin(theta), -std::cos(theta)}; }

// A disc of radius r centred at c lies in waste: its centre is in waste and no boundary
// comes closer than r (less a tolerance for chords lying inside flattened arcs). In waste
// the clearance is minus the depth, so the disc is free when the depth is at most
// -(r - eps): a bound from the depth grid often says so, or not, without a query at c
// (consecutive samples' disc centres share cells).
bool disc_free(const WasteMap& waste, Point c, double r, double eps) {
  const double level = -(r - eps);
  if (!(level < 0)) {
    const double d = waste.depth(c);
    return d < 0 && -d >= r - eps;
  }
  return !waste.deeper_than(c, level);
}

// The straight segment between two disc centres keeps a disc of (nearly) radius r in waste,
// tested every quarter radius.
bool centres_connected(const WasteMap& waste, Point a, Point b, double r, double eps) {
  const double len = geometry::distance(a, b);
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * r))));
  for (int i = 0; i <= n; ++i) {
    const Point q = a + (static_cast<double>(i) / n) * (b - a);
    if (!disc_free(waste, q, r - tuning::kSlideDiscShrink * r, eps)) return false;
  }
  return true;
}

// Components of on-closure samples that share waste (union-find over sample indices).
class Components {
 public:
  explicit Components(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  size_t find(size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void join(size_t a, size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<size_t> parent_;
};

class ClosureFinder {
 public:
  ClosureFinder(std::vector<Sample>& samples, const WasteMap& waste, const PlannerConfig& cfg)
      : smp_(samples),
        waste_(waste),
        n_(samples.size()),
        r_(2.0 * cfg.rmin),
        eps_(2.0 * cfg.waste_tol + tuning::kDiscSlack * r_),
        comp_(samples.size()) {}

  void run(bool is_hole) {
    place_discs();
    join_neighbours();
    const size_t keep = is_hole ? largest() : unbounded();
    for (size_t k = 0; k < n_; ++k)
      if (smp_[k].on_closure && comp_.find(k) != keep) smp_[k].on_closure = false;
  }

 private:
  // A 2*Rmin disc in waste touching the curve at each sample; at a convex corner the disc
  // may touch it at any normal between those of its two edges.
  void place_discs() {
    static constexpr double kFractions[] = {0.5, 0.0, 1.0, 0.25, 0.75};
    for (Sample& s : smp_) {
      if (s.corner && s.theta_out - s.theta_in < 0) continue;  // reflex corner: no disc
      const int tries = s.corner ? 5 : 1;
      for (int t = 0; t < tries && !s.on_closure; ++t) {
        const double th = s.theta_in + kFractions[t] * (s.theta_out - s.theta_in);
        const Point c = s.p + r_ * right_normal(th);
        if (disc_free(waste_, c, r_, eps_)) {
          s.on_closure = true;
          s.disc_centre = c;
        }
      }
    }
  }

  // Neighbouring on-closure samples share waste; runs separated by inner stretches share it
  // when a disc can slide straight from one to the other.
  void join_neighbours() {
    for (size_t k = 0; k < n_; ++k) {
      const size_t prev = (k + n_ - 1) % n_, next = (k + 1) % n_;
      if (smp_[k].on_closure && smp_[prev].on_closure) comp_.join(k, prev);
      if (smp_[k].on_closure && !smp_[prev].on_closure) run_first_.push_back(k);
      if (smp_[k].on_closure && !smp_[next].on_closure) run_last_.push_back(k);
    }
    if (run_first_.empty()) return;
    // run_last_[i] is followed (after inner samples) by the next run's first.
    for (size_t a : run_last_) {
      auto it = std::upper_bound(run_first_.begin(), run_first_.end(), a);
      const size_t b = it == run_first_.end() ? run_first_.front() : *it;
      if (comp_.find(a) == comp_.find(b)) continue;
      if (centres_connected(waste_, smp_[a].disc_centre, smp_[b].disc_centre, r_, eps_)) comp_.join(a, b);
    }
  }

  // A hole: the largest component is where its pilot hole goes.
  size_t largest() {
    std::vector<double> weight(n_, 0.0);
    for (size_t k = 0; k < n_; ++k)
      if (smp_[k].on_closure) weight[comp_.find(k)] += 1.0;
    size_t keep = n_;
    double best = 0;
    for (size_t k = 0; k < n_; ++k)
      if (weight[k] > best) {
        best = weight[k];
        keep = k;
      }
    return keep;
  }

  // The disc slides straight out along its normal until it clears the loop's bounding box.
  bool slides_out(const Sample& sm, const geometry::BBox& box) const {
    const Point c = sm.disc_centre, d = (1.0 / r_) * (c - sm.p);
    double t = INFINITY;  // along d until the disc is clear of the box
    if (d.x > 1e-9) t = std::min(t, (box.xmax + r_ - c.x) / d.x);
    if (d.x < -1e-9) t = std::min(t, (box.xmin - r_ - c.x) / d.x);
    if (d.y > 1e-9) t = std::min(t, (box.ymax + r_ - c.y) / d.y);
    if (d.y < -1e-9) t = std::min(t, (box.ymin - r_ - c.y) / d.y);
    return std::isfinite(t) && centres_connected(waste_, c, c + std::max(t, 0.0) * d, r_, eps_);
  }

  // An outer boundary: the component of the disc farthest out in x (it sees the unbounded
  // waste), joined by every run whose disc slides out of the bounding box: however the
  // inner stretches between it and its neighbours bend, a shallow bay is not a pocket.
  size_t unbounded() {
    size_t extreme = n_;
    double best_x = -INFINITY;
    for (size_t k = 0; k < n_; ++k)
      if (smp_[k].on_closure && smp_[k].disc_centre.x > best_x) {
        best_x = smp_[k].disc_centre.x;
        extreme = k;
      }
    if (extreme == n_) return n_;
    geometry::BBox box;
    for (const Sample& sm : smp_) box.add(sm.p);
    for (size_t a : run_first_) {
      if (comp_.find(a) == comp_.find(extreme)) continue;
      // The run's first, middle and last samples.
      size_t len = 1;
      while (smp_[(a + len) % n_].on_closure && len < n_) ++len;
      for (size_t k : {a, (a + len / 2) % n_, (a + len - 1) % n_})
        if (slides_out(smp_[k], box)) {
          comp_.join(a, extreme);
          break;
        }
    }
    return comp_.find(extreme);
  }

  std::vector<Sample>& smp_;
  const WasteMap& waste_;
  const size_t n_;
  const double r_, eps_;
  Components comp_;
  std::vector<size_t> run_first_, run_last_;
};

}  // namespace

void find_closure(std::vector<Sample>& samples, const WasteMap& waste, const PlannerConfig& cfg, bool is_hole) {
  if (samples.empty()) return;
  ClosureFinder(samples, waste, cfg).run(is_hole);
}

geometry::Polyline closure_boundary(const LoopSections& secs, const WasteMap& waste, double r) {
  const auto& smp = secs.samples;
  geometry::Polyline out;
  const size_t n = smp.size();
  size_t start = n;
  for (size_t k = 0; k < n; ++k)
    if (smp[k].on_closure) { start = k; break; }
  if (start == n) return out;
  for (size_t i = 0; i < n; ++i) {
    const size_t k = (start + i) % n;
    if (!smp[k].on_closure) continue;
    out.push_back(smp[k].p);
    const size_t next = (k + 1) % n;
    if (smp[next].on_closure) continue;
    size_t b = next;
    while (!smp[b].on_closure) b = (b + 1) % n;
    const Point ca = smp[k].disc_centre, cb = smp[b].disc_centre;
    const int steps = std::max(2, static_cast<int>(geometry::distance(ca, cb) / std::max(1.0, 0.02 * r)));
    for (int j = 1; j < steps; ++j) {
      const Point c = ca + (static_cast<double>(j) / steps) * (cb - ca);
      const double clear = waste.clearance(c);
      if (clear <= 0) continue;
      // Nearest boundary point lies at distance `clear`; the disc of radius r touches the
      // closure there, along the same direction.
      geometry::Point toward{};
      {
        // Direction to the nearest boundary point, by a small probe of the clearance field.
        const double e = 1e-3 * r;
        const double gx = waste.clearance(c + Point{e, 0}) - waste.clearance(c - Point{e, 0});
        const double gy = waste.clearance(c + Point{0, e}) - waste.clearance(c - Point{0, e});
        const double g = std::hypot(gx, gy);
        if (g == 0) continue;
        toward = {-gx / g, -gy / g};
      }
      out.push_back(c + r * toward);
    }
  }
  return out;
}

}  // namespace kerf::planner
