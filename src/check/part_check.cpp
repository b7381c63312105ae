// Check (4): nothing enters a part, the path widened by half the kerf (docs/check.md).
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "check/check_context.hpp"
#include "check/material.hpp"

namespace kerf::check::detail {
namespace {

// The depth into material of every move of the path. Use: PartCheck(c, material).run().
class PartCheck {
 public:
  PartCheck(Context& c, const Material& mat)
      : c_(c), mat_(mat), e_(0.5 * c.rep.kerf), tau_(c.tol.part_penetration - e_), margin_(std::abs(tau_) + 0.2) {}

  void run() {
    std::vector<char> row_done(c_.rows.size(), 0);
    for (size_t i = 0; i < c_.steps.size(); ++i) {
      if (c_.steps[i].lifted) continue;
      check_move(i, i + 1);
      row_done[i] = row_done[i + 1] = 1;
    }
    for (size_t i = 0; i < c_.rows.size(); ++i)
      if (!row_done[i]) check_move(i, i);
  }

 private:
  static constexpr double kCap = 20.0;  // deeper than this is reported as "at least"

  struct Piece {
    double f0, f1, g0, g1;  // a stretch of the move and the depths at its ends
  };

  // Signed depth of q (positive in material) from the candidate edges, exact when the
  // nearest lies within `guarantee`; otherwise only the side is known: +inf or -guarantee.
  double depth(Point q, double guarantee) const {
    std::optional<SegmentHit> best;
    for (size_t k : cand_) {
      const SegmentHit h = closest_on(mat_.grid().segments()[k], q, k);
      if (!best || h.distance < best->distance) best = h;
    }
    if (best && best->distance <= guarantee) return mat_.inside_by_nearest(q, *best) ? best->distance : -best->distance;
    return mat_.inside_by_ray(q) ? kInf : -guarantee;
  }

  // Depth is 1-Lipschitz: a point within D of one `known_` deep inside cannot be deeper than
  // its depth + D, so the costly exact search is skipped when that cannot beat the worst of
  // the current run (a path running deep through a part stays fast).
  void report(long row, double t, Point q, double g, double from) {
    double d = g;
    if (!std::isfinite(g)) {
      const double bound = known_ ? known_->second + geometry::distance(known_->first, q) : kInf;
      if (bound + e_ <= c_.rec.open_amount(ViolationKind::EntersPart, row)) {
        d = from;
      } else {
        d = mat_.distance_up_to(q, from, kCap);
        known_ = {q, d};
      }
    }
    const double pen = d + e_;
    c_.rec.add(ViolationKind::EntersPart, row, t, q, pen, c_.tol.part_penetration, [&] {
      return fmt("enters the part by %s%.3f mm (limit %.2f mm%s)", d >= kCap ? "at least " : "", pen,
                 c_.tol.part_penetration, e_ > 0 ? fmt("; includes half the kerf, %.3f mm", e_).c_str() : "");
    });
  }

  // The boundary edges within `reach` of `mid`, into cand_.
  void candidates(Point mid, double reach) {
    cand_.clear();
    geometry::BBox box;
    box.add(Point{mid.x - reach, mid.y - reach});
    box.add(Point{mid.x + reach, mid.y + reach});
    mat_.grid().for_each_in_box(box, [&](size_t k) {
      if (closest_on(mat_.grid().segments()[k], mid, k).distance <= reach) cand_.push_back(k);
    });
  }

  // The deepest point of a -> b found by bisecting while the 1-Lipschitz bound on the depth
  // between two samples, (g0 + g1 + length) / 2, does not settle it: {depth, fraction}.
  std::pair<double, double> deepest(Point a, Point b, double guarantee) const {
    const double len = geometry::distance(a, b);
    const double ga = depth(a, guarantee), gb = depth(b, guarantee);
    std::pair<double, double> worst = ga >= gb ? std::pair{ga, 0.0} : std::pair{gb, 1.0};
    std::vector<Piece> todo;
    if (worst.first <= tau_) todo.push_back({0.0, 1.0, ga, gb});
    while (!todo.empty() && worst.first <= tau_) {
      const Piece p = todo.back();
      todo.pop_back();
      const double l = (p.f1 - p.f0) * len;
      if (0.5 * (p.g0 + p.g1 + l) <= tau_ || l < 0.005) continue;
      const double fm = 0.5 * (p.f0 + p.f1);
      const double gm = depth(lerp(a, b, fm), guarantee);
      if (gm > worst.first) worst = {gm, fm};
      todo.push_back({p.f0, fm, p.g0, gm});
      todo.push_back({fm, p.f1, gm, p.g1});
    }
    return worst;
  }

  // One move from row i to row j (a single point when i == j).
  void check_move(size_t i, size_t j) {
    const TrajectoryRow &ra = c_.rows[i], &rb = c_.rows[j];
    const Point a = at(ra), b = at(rb);
    const double len = geometry::distance(a, b);
    const Point mid = lerp(a, b, 0.5);
    const double reach = len + margin_;
    candidates(mid, reach);
    ++c_.rep.checked[static_cast<size_t>(Check::Part)];
    const double guarantee = reach - 0.5 * len;  // for every point of the move
    auto t_at = [&](double f) { return ra.t + f * (rb.t - ra.t); };
    if (cand_.empty()) {
      if (mat_.inside_by_ray(mid)) report(static_cast<long>(i), t_at(0.5), mid, kInf, reach);
      return;
    }
    const auto [worst, f] = deepest(a, b, guarantee);
    if (worst > tau_) report(static_cast<long>(f >= 1.0 ? j : i), t_at(f), lerp(a, b, f), worst, guarantee);
  }

  Context& c_;
  const Material& mat_;
  const double e_;       // half the kerf
  const double tau_;     // allowed signed depth of the blade's centre
  const double margin_;  // edges this far past a move's length can matter
  std::vector<size_t> cand_;
  std::optional<std::pair<Point, double>> known_;
};

}  // namespace

void check_part(Context& c, const Material& mat) {
  if (mat.empty()) return;
  PartCheck(c, mat).run();
}

}  // namespace kerf::check::detail
