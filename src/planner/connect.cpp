#include "planner/connect.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/invariant.hpp"
#include "planner/primitive_reach.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;
using geometry::Pose;
constexpr double kPi = std::numbers::pi;

// The link's own end poses, looked at along the primitives (primitive_reach.hpp): a leg
// that leaves the link's start, or arrives at its goal, is turned away by that segment.
struct LinkEnds {
  PrimitiveReach* start = nullptr;  // the leg leaves the link's start
  PrimitiveReach* goal = nullptr;   // the leg arrives at the link's goal
  bool leave(const DubinsSolution& s) const { return (start && start->leaves(s)) || (goal && goal->leaves(s)); }
};

// Shortest word that stays in waste, if any (shorter than `limit`). With a memo, the words
// it already found leave the waste are not tested again, and a word found is rebuilt from
// its solution: the same path, bit for bit. Words whose end segments leave the waste at the
// link's ends are turned away unbuilt, as the path test would turn them away.
std::optional<DubinsPath> best_in_waste(const Pose& a, const Pose& b, const ConnectContext& ctx, LinkEnds ends,
                                        double limit = INFINITY) {
  bool fresh = true;
  LegMemo::Entry* known = ctx.legs ? &ctx.legs->slot(a, b, fresh) : nullptr;
  if (known && !fresh) {
    if (known->found)
      return known->word.length < limit ? std::optional(dubins_build(a, ctx.rmin, known->word)) : std::nullopt;
    if (known->searched_below >= limit) return std::nullopt;
  }
  const double skip_below = known ? known->searched_below : 0.0;
  // Each word's geometry is built only when it is tested, all from one sincos of a's heading.
  std::optional<TrigPose> start;
  for (const DubinsSolution& s : dubins_solutions_by_length(a, b, ctx.rmin)) {
    if (s.length >= limit) {
      if (known) known->searched_below = limit;
      return std::nullopt;
    }
    if (s.length < skip_below) continue;  // tested before: it left the waste
    if (ends.leave(s)) {
      // Debug builds check the promise on every word turned away (a memo entry counts it as
      // tested and failed, as the path test would have it).
      KERF_ASSERT(!ctx.waste->path_in_waste(dubins_build(a, ctx.rmin, s)),
                  "a word turned away by its end segment fails the path test too");
      continue;
    }
    if (!start) start.emplace(a);
    DubinsPath p = dubins_build(*start, ctx.rmin, s);
    if (ctx.waste->path_in_waste(p)) {
      if (known) {
        known->found = true;
        known->word = s;
      }
      return p;
    }
  }
  if (known) known->searched_below = INFINITY;
  return std::nullopt;
}

// Below no limit (no candidate of the search found yet) the lower bound turns nothing away:
// Dubins lengths between finite poses are finite. It is not computed then.
Connection two_legs(const Pose& from, const Pose& via, const Pose& to, const ConnectContext& ctx,
                    const LinkEnds& ends, double limit, LinkKind kind) {
  Connection c;
  if (limit < INFINITY &&
      shortest_dubins_length(from, via, ctx.rmin) + shortest_dubins_length(via, to, ctx.rmin) >= limit)
    return c;
  auto first = best_in_waste(from, via, ctx, {ends.start, nullptr}, limit);
  if (!first) return c;
  auto second = best_in_waste(via, to, ctx, {nullptr, ends.goal}, limit - first->length);
  if (!second) return c;
  c.ok = true;
  c.kind = kind;
  c.legs = {*first, *second};
  c.length = first->length + second->length;
  return c;
}

}  // namespace

Connection connect(const Pose& from, const Pose& to, const ConnectContext& ctx, ConnectLevel level) {
  Connection c;
  const double scale = std::max(1.0, ctx.rmin);
  if (geometry::distance(from.p, to.p) <= 1e-9 * scale &&
      std::abs(geometry::wrap_angle(from.theta - to.theta)) <= 1e-9) {
    c.ok = true;
    c.kind = LinkKind::Direct;
    return c;
  }
  PrimitiveReach leaving(*ctx.waste, from, ctx.rmin, PrimitiveReach::End::Start);
  PrimitiveReach arriving(*ctx.waste, to, ctx.rmin, PrimitiveReach::End::Goal);
  const LinkEnds ends{&leaving, &arriving};
  if (auto p = best_in_waste(from, to, ctx, ends)) {
    c.ok = true;
    c.kind = LinkKind::Dubins;
    c.legs = {*p};
    c.length = p->length;
    return c;
  }
  if (level == ConnectLevel::Single) return c;
  // Double Dubins: through the far side of a 2*Rmin disc tangent at either end, heading
  // reversed (the paper's FINDMID), on whichever side of the pose the disc fits.
  Connection best;
  double limit = INFINITY;
  for (const Pose& base : {from, to}) {
    for (double side : {-1.0, 1.0}) {
      const Point n{side * std::sin(base.theta), -side * std::cos(base.theta)};
      const Pose mirror{base.p + (tuning::kMirrorRmin * ctx.rmin) * n, base.theta + kPi};
      Connection cand = two_legs(from, mirror, to, ctx, ends, limit, LinkKind::DoubleDubins);
      if (cand.ok && cand.length < limit) {
        best = cand;
        limit = cand.length;
      }
    }
  }
  if (best.ok) return best;
  // Search: one via pose at a disc centre in open waste, a few headings, nearest first.
  std::vector<Point> vias = ctx.via_points;
  std::sort(vias.begin(), vias.end(), [&](Point a, Point b) {
    return geometry::distance(from.p, a) + geometry::distance(a, to.p) <
           geometry::distance(from.p, b) + geometry::distance(b, to.p);
  });
  size_t tried = 0;
  for (Point v : vias) {
    if (++tried > tuning::kMaxVias) break;
    for (int k = 0; k < tuning::kViaHeadings; ++k) {
      const Pose via{v, 2.0 * kPi * k / tuning::kViaHeadings};
      Connection cand = two_legs(from, via, to, ctx, ends, limit, LinkKind::Search);
      if (cand.ok && cand.length < limit) {
        best = cand;
        limit = cand.length;
      }
    }
  }
  return best;
}

}  // namespace kerf::planner
