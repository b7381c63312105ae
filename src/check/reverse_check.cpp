// Check (3): reverse moves only back along earlier forward kerf, with its heading (docs/check.md).
#include <algorithm>
#include <cmath>

#include "check/check_context.hpp"
#include "check/segment_grid.hpp"

namespace kerf::check::detail {
namespace {

// The forward kerf cut so far, and each reverse sample against it. Use:
// ReverseCheck(c).run() (nothing to do when the path never reverses).
class ReverseCheck {
 public:
  explicit ReverseCheck(Context& c)
      : c_(c),
        rd_(c.tol.reverse_distance + c.tol.position_resolution),
        kallow_(c.kmax * (1.0 + c.tol.curvature_relative)) {
    double total = 0.0;
    for (size_t i = 0; i < c.steps.size(); ++i) {
      if (c.steps[i].sigma <= 0 || c.steps[i].still) continue;
      kerf_.push_back({at(c.rows[i]), at(c.rows[i + 1])});
      owner_.push_back(i);
      total += c.steps[i].length;
    }
    grid_ = SegmentGrid(kerf_, std::max(total / static_cast<double>(std::max<size_t>(kerf_.size(), 1)), 0.5));
  }

  void run() {
    for (size_t i = 0; i < c_.steps.size(); ++i) {
      const Step& s = c_.steps[i];
      if (s.sigma >= 0) continue;
      const size_t m = std::max<size_t>(1, static_cast<size_t>(std::ceil(s.length / c_.tol.reverse_step)));
      const bool from_start = i == 0 || c_.steps[i - 1].sigma >= 0 || c_.steps[i - 1].lifted;
      for (size_t j = from_start ? 0 : 1; j <= m; ++j) sample(i, static_cast<double>(j) / static_cast<double>(m), j == m);
    }
  }

 private:
  // The point at fraction f of reverse move i (its end row when `last`).
  void sample(size_t i, double f, bool last) {
    const Step& s = c_.steps[i];
    const TrajectoryRow &a = c_.rows[i], &b = c_.rows[i + 1];
    const Point q = lerp(at(a), at(b), f);
    const double th = a.theta + f * s.dtheta;
    const double t = a.t + f * (b.t - a.t);
    const long row = static_cast<long>(last ? i + 1 : i);
    ++c_.rep.checked[static_cast<size_t>(Check::Reverse)];
    double best_excess = kInf, best_heading = kInf;  // smallest (difference - slack), its difference
    bool near = false;
    geometry::BBox box;
    box.add(Point{q.x - rd_, q.y - rd_});
    box.add(Point{q.x + rd_, q.y + rd_});
    grid_.for_each_in_box(box, [&](size_t k) {
      if (owner_[k] >= i) return;  // only kerf cut before this move
      const SegmentHit h = closest_on(kerf_[k], q, k);
      if (h.distance > rd_) return;
      near = true;
      // Headings interpolated linearly along chords of paths with |curvature| <= K are
      // off by at most K L / 4 for each chord: allow that on top of the tolerance.
      const size_t o = owner_[k];
      const double kth = c_.rows[o].theta + h.u * c_.steps[o].dtheta;
      const double slack = kallow_ * (c_.steps[o].length + s.length) / 4.0;
      const double diff = std::abs(wrap_pi(th - kth));
      if (diff - slack < best_excess) {
        best_excess = diff - slack;
        best_heading = diff;
      }
    });
    if (!near)
      off_kerf(i, row, t, q);
    else if (best_excess > c_.tol.reverse_heading)
      c_.rec.add(ViolationKind::ReverseHeading, row, t, q, best_heading, c_.tol.reverse_heading, [&] {
        return fmt("reverses along the kerf with a heading %.2f deg off the one it was cut with (limit %.2f deg)",
                   deg(best_heading), deg(c_.tol.reverse_heading));
      });
  }

  // A sample of move i with no earlier kerf near: how far the nearest is, out to 64 mm.
  void off_kerf(size_t i, long row, double t, Point q) {
    double dist = kInf;
    for (double r = 1.0; r <= 64.0 && !std::isfinite(dist); r *= 4.0)
      if (auto h = grid_.nearest(q, r, [&](size_t k) { return owner_[k] < i; })) dist = h->distance;
    c_.rec.add(ViolationKind::ReverseOffKerf, row, t, q, dist, c_.tol.reverse_distance, [&] {
      return std::isfinite(dist)
                 ? fmt("reverses %.3f mm off the earlier forward kerf (limit %.2f mm)", dist, c_.tol.reverse_distance)
                 : std::string("reverses where no earlier forward kerf lies within 64 mm");
    });
  }

  Context& c_;
  const double rd_;      // how near earlier kerf a reverse sample must be
  const double kallow_;  // the largest curvature allowed, for the heading slack
  std::vector<Segment> kerf_;
  std::vector<size_t> owner_;  // the step each kerf segment was cut in
  SegmentGrid grid_;
};

}  // namespace

// (3) Reverse samples on earlier forward kerf, with the heading cut there.
void check_reverse(Context& c) {
  if (std::none_of(c.steps.begin(), c.steps.end(), [](const Step& s) { return s.sigma < 0; })) return;
  ReverseCheck(c).run();
}

}  // namespace kerf::check::detail
