// Check (3): reverse moves only back along earlier forward kerf, with its heading (docs/check.md).
#include <algorithm>
#include <cmath>

#include "check/check_context.hpp"
#include "check/segment_grid.hpp"

namespace kerf::check::detail {

// (3) Reverse samples on earlier forward kerf, with the heading cut there.
void check_reverse(Context& c) {
  std::vector<Segment> kerf;
  std::vector<size_t> owner;
  double total = 0.0;
  for (size_t i = 0; i < c.steps.size(); ++i) {
    if (c.steps[i].sigma <= 0 || c.steps[i].still) continue;
    kerf.push_back({at(c.rows[i]), at(c.rows[i + 1])});
    owner.push_back(i);
    total += c.steps[i].length;
  }
  bool any_reverse = false;
  for (const Step& s : c.steps) any_reverse |= s.sigma < 0;
  if (!any_reverse) return;
  const SegmentGrid grid(kerf, std::max(total / static_cast<double>(std::max<size_t>(kerf.size(), 1)), 0.5));
  const double rd = c.tol.reverse_distance + c.tol.position_resolution;
  const double kallow = c.kmax * (1.0 + c.tol.curvature_relative);
  for (size_t i = 0; i < c.steps.size(); ++i) {
    const Step& s = c.steps[i];
    if (s.sigma >= 0) continue;
    const TrajectoryRow &a = c.rows[i], &b = c.rows[i + 1];
    const size_t m = std::max<size_t>(1, static_cast<size_t>(std::ceil(s.length / c.tol.reverse_step)));
    const bool from_start = i == 0 || c.steps[i - 1].sigma >= 0 || c.steps[i - 1].lifted;
    for (size_t j = from_start ? 0 : 1; j <= m; ++j) {
      const double f = static_cast<double>(j) / static_cast<double>(m);
      const Point q = lerp(at(a), at(b), f);
      const double th = a.theta + f * s.dtheta;
      const double t = a.t + f * (b.t - a.t);
      const long row = static_cast<long>(j == m ? i + 1 : i);
      ++c.rep.checked[static_cast<size_t>(Check::Reverse)];
      double best_excess = kInf, best_heading = kInf;  // smallest (difference - slack), its difference
      bool near = false;
      geometry::BBox box;
      box.add(Point{q.x - rd, q.y - rd});
      box.add(Point{q.x + rd, q.y + rd});
      grid.for_each_in_box(box, [&](size_t k) {
        if (owner[k] >= i) return;  // only kerf cut before this move
        const SegmentHit h = detail::closest_on(kerf[k], q, k);
        if (h.distance > rd) return;
        near = true;
        // Headings interpolated linearly along chords of paths with |curvature| <= K are
        // off by at most K L / 4 for each chord: allow that on top of the tolerance.
        const size_t o = owner[k];
        const double kth = c.rows[o].theta + h.u * c.steps[o].dtheta;
        const double slack = kallow * (c.steps[o].length + s.length) / 4.0;
        const double diff = std::abs(wrap_pi(th - kth));
        if (diff - slack < best_excess) {
          best_excess = diff - slack;
          best_heading = diff;
        }
      });
      if (!near) {
        double dist = kInf;
        for (double r = 1.0; r <= 64.0 && !std::isfinite(dist); r *= 4.0)
          if (auto h = grid.nearest(q, r, [&](size_t k) { return owner[k] < i; })) dist = h->distance;
        c.rec.add(ViolationKind::ReverseOffKerf, row, t, q, dist, c.tol.reverse_distance, [&] {
          return std::isfinite(dist)
                     ? fmt("reverses %.3f mm off the earlier forward kerf (limit %.2f mm)", dist, c.tol.reverse_distance)
                     : std::string("reverses where no earlier forward kerf lies within 64 mm");
        });
      } else if (best_excess > c.tol.reverse_heading) {
        c.rec.add(ViolationKind::ReverseHeading, row, t, q, best_heading, c.tol.reverse_heading, [&] {
          return fmt("reverses along the kerf with a heading %.2f deg off the one it was cut with (limit %.2f deg)",
                     deg(best_heading), deg(c.tol.reverse_heading));
        });
      }
    }
  }
}

}  // namespace kerf::check::detail
