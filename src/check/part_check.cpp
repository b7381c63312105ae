// Check (4): nothing enters a part, the path widened by half the kerf (docs/check.md).
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "check/check_context.hpp"
#include "check/material.hpp"

namespace kerf::check::detail {

// (4) Nothing enters a part: depth into material of the path widened by half the kerf.
void check_part(Context& c, const Material& mat) {
  if (mat.empty()) return;
  const double e = 0.5 * c.rep.kerf;
  const double tau = c.tol.part_penetration - e;  // allowed signed depth of the blade's centre
  const double margin = std::abs(tau) + 0.2;
  const double cap = 20.0;  // deeper than this is reported as "at least"
  std::vector<size_t> cand;
  // Signed depth of q (positive in material) from the candidate edges, exact when the
  // nearest lies within `guarantee`; otherwise only the side is known: +inf or -guarantee.
  auto depth = [&](Point q, double guarantee) {
    std::optional<SegmentHit> best;
    for (size_t k : cand) {
      const SegmentHit h = detail::closest_on(mat.grid().segments()[k], q, k);
      if (!best || h.distance < best->distance) best = h;
    }
    if (best && best->distance <= guarantee) return mat.inside_by_nearest(q, *best) ? best->distance : -best->distance;
    return mat.inside_by_ray(q) ? kInf : -guarantee;
  };
  std::vector<char> row_done(c.rows.size(), 0);
  // Depth is 1-Lipschitz: a point within D of one `known` deep inside cannot be deeper
  // than its depth + D, so the costly exact search is skipped when that cannot beat the
  // worst of the current run (a path running deep through a part stays fast).
  std::optional<std::pair<Point, double>> known;
  auto report = [&](long row, double t, Point q, double g, double from) {
    double d = g;
    if (!std::isfinite(g)) {
      const double bound = known ? known->second + geometry::distance(known->first, q) : kInf;
      if (bound + e <= c.rec.open_amount(ViolationKind::EntersPart, row)) {
        d = from;
      } else {
        d = mat.distance_up_to(q, from, cap);
        known = {q, d};
      }
    }
    const double pen = d + e;
    c.rec.add(ViolationKind::EntersPart, row, t, q, pen, c.tol.part_penetration, [&] {
      return fmt("enters the part by %s%.3f mm (limit %.2f mm%s)", d >= cap ? "at least " : "", pen,
                 c.tol.part_penetration, e > 0 ? fmt("; includes half the kerf, %.3f mm", e).c_str() : "");
    });
  };
  // One move (or a single point when a == b): bisect while the 1-Lipschitz bound on the
  // depth between two samples, (ga + gb + len) / 2, does not settle it.
  auto check_move = [&](size_t i, size_t j) {
    const TrajectoryRow &ra = c.rows[i], &rb = c.rows[j];
    const Point a = at(ra), b = at(rb);
    const double len = geometry::distance(a, b);
    const Point mid = lerp(a, b, 0.5);
    const double reach = len + margin;
    cand.clear();
    geometry::BBox box;
    box.add(Point{mid.x - reach, mid.y - reach});
    box.add(Point{mid.x + reach, mid.y + reach});
    mat.grid().for_each_in_box(box, [&](size_t k) {
      if (detail::closest_on(mat.grid().segments()[k], mid, k).distance <= reach) cand.push_back(k);
    });
    ++c.rep.checked[static_cast<size_t>(Check::Part)];
    const double guarantee = reach - 0.5 * len;  // for every point of the move
    auto t_at = [&](double f) { return ra.t + f * (rb.t - ra.t); };
    if (cand.empty()) {
      if (mat.inside_by_ray(mid)) report(static_cast<long>(i), t_at(0.5), mid, kInf, reach);
      return;
    }
    struct Piece {
      double f0, f1, g0, g1;
    };
    std::vector<Piece> todo;
    const double ga = depth(a, guarantee), gb = depth(b, guarantee);
    double worst = -kInf, worst_f = 0.0;
    auto note = [&](double g, double f) {
      if (g > worst) {
        worst = g;
        worst_f = f;
      }
    };
    note(ga, 0.0);
    note(gb, 1.0);
    if (worst <= tau) todo.push_back({0.0, 1.0, ga, gb});
    while (!todo.empty() && worst <= tau) {
      const Piece p = todo.back();
      todo.pop_back();
      const double l = (p.f1 - p.f0) * len;
      if (0.5 * (p.g0 + p.g1 + l) <= tau || l < 0.005) continue;
      const double fm = 0.5 * (p.f0 + p.f1);
      const double gm = depth(lerp(a, b, fm), guarantee);
      note(gm, fm);
      todo.push_back({p.f0, fm, p.g0, gm});
      todo.push_back({fm, p.f1, gm, p.g1});
    }
    if (worst > tau) report(static_cast<long>(worst_f >= 1.0 ? j : i), t_at(worst_f), lerp(a, b, worst_f), worst, guarantee);
  };
  for (size_t i = 0; i < c.steps.size(); ++i) {
    if (c.steps[i].lifted) continue;
    check_move(i, i + 1);
    row_done[i] = row_done[i + 1] = 1;
  }
  for (size_t i = 0; i < c.rows.size(); ++i)
    if (!row_done[i]) check_move(i, i);
}

}  // namespace kerf::check::detail
