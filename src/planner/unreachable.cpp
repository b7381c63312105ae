#include "planner/unreachable.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <thread>

#include "planner/coverage.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;

// Why a stretch [u.s0, u.s0 + u.length] is out of reach: the types of its samples, and
// how tightly it bends round the waste.
std::string why_unreachable(const Unreachable& u, const Curve& c, const LoopSections& secs, double rmin) {
  TypeCounts kinds;
  double tightest_round_waste = 0.0;  // curvature bending round the waste (material on the left)
  const Sample* nearest = nullptr;
  double nearest_d = INFINITY;
  const double mid_s = c.wrap(u.s0 + 0.5 * u.length);
  for (const Sample& s : secs.samples) {
    const double rel = std::fmod(s.s - u.s0 + c.length(), c.length());
    if (rel <= u.length) {
      kinds.add(s.type);
      tightest_round_waste = std::max(tightest_round_waste, -s.kappa);
    }
    const double d = std::min(std::abs(s.s - mid_s), c.length() - std::abs(s.s - mid_s));
    if (d < nearest_d) {
      nearest_d = d;
      nearest = &s;
    }
  }
  // A stretch shorter than a sample step holds no sample: the nearest one speaks for it.
  if (kinds.total() == 0 && nearest) {
    kinds.add(nearest->type);
    tightest_round_waste = std::max(tightest_round_waste, -nearest->kappa);
  }
  const bool any_closure =
      std::any_of(secs.samples.begin(), secs.samples.end(), [](const Sample& s) { return s.on_closure; });
  std::string why;
  if (!any_closure)
    why = "no 2*Rmin disc fits anywhere on the waste side of this loop: the blade cannot turn there";
  else if (kinds.of(SectionType::S) >= kinds.of(SectionType::I) && kinds.of(SectionType::S) > 0)
    why = "tighter than Rmin inside the closure (S): no branch from a neighbouring cut reaches it";
  else if (kinds.of(SectionType::I) > 0)
    why = "inside the closure (I) with no way in from the waste the cut starts from";
  else
    why = "no loop in waste could reach it (C)";
  // A curve that bends round the waste tighter than Rmin is out of any blade path's reach
  // but a point: say what would cut it.
  if (tightest_round_waste * rmin > 1.0) {
    const double r = 1.0 / tightest_round_waste;
    why += "; it curves round the waste at radius " + std::to_string(static_cast<int>(std::round(r))) +
           " mm: a blade with Rmin up to that, or a drill of that radius, cuts it";
  }
  return why;
}

// Bounds from the distance being 1-Lipschitz keep this far (mm) from their threshold, clear
// of the distance query's rounding.
constexpr double kRoundingMm = 1e-9;

// The remedy's fan: points at radii `radii` along directions `dirs` from `from`, searched
// radius by radius, each radius across the fan (the order decides between equal points).
// Every point is `from + r * dir` computed the one way, so each search sees the same points.
struct Fan {
  Point from;
  std::vector<Point> dirs;
  std::vector<double> radii;
  Point at(size_t ri, size_t t) const { return from + radii[ri] * dirs[t]; }
};

Fan remedy_fan(Point mid, double heading, double rmin) {
  Fan f{mid, {}, {}};
  const Point n{std::sin(heading), -std::cos(heading)};
  for (int turn = -tuning::kRemedyFanSteps; turn <= tuning::kRemedyFanSteps; ++turn) {
    const double ang = turn * tuning::kRemedyFanStep;
    f.dirs.push_back({n.x * std::cos(ang) - n.y * std::sin(ang), n.x * std::sin(ang) + n.y * std::cos(ang)});
  }
  const double step = std::max(1.0, rmin / tuning::kRemedyStepsPerRmin);
  for (double r = 1.0; r <= tuning::kRemedyReachRmin * rmin; r += step) f.radii.push_back(r);
  return f;
}

// The straight way out along one ray. If the way from the fan's origin to a waste point P
// of the ray leaves the waste, so does the way to every waste point beyond P: [from, P] is
// part of it, cut at the same crossings, and the piece that went too deep into material is
// not the last one (the last piece ends at P, in waste, and meets no boundary inside). So
// a ray is closed for good at the first such point (the radius index `closed_from`), and a
// way that stays in waste to P vouches for P's whole clearance disc: a further waste point
// within it is reached by the same pieces, the last one longer and still in waste.
struct RayWay {
  size_t closed_from = SIZE_MAX;
  Point vouched{};             // a waste point the way reaches, and
  double vouched_radius = 0;   // its clearance: the points within it are reached too
  bool crossed_material = false;  // a point in material was seen since `vouched`
  bool reaches(Point q) const { return geometry::distance(q, vouched) < vouched_radius; }
  void reached(Point q, double clearance) {
    vouched = q;
    vouched_radius = clearance * kClearanceShrink;
    crossed_material = false;
  }
  // kClearanceShrink keeps the disc inside the distance query's rounding.
  static constexpr double kClearanceShrink = 1.0 - 1e-9;
};

// Whether the way to waste point q (depth d < 0), radius index ri of the ray, stays in waste.
bool way_in_waste(RayWay& way, const Fan& fan, size_t ri, Point q, double d, const WasteMap& waste) {
  if (way.reaches(q)) {
    way.reached(q, -d);
    return true;
  }
  if (!waste.segment_in_waste(fan.from, q, d < 0)) {
    way.closed_from = ri;
    return false;
  }
  way.reached(q, -d);
  return true;
}

// The first point of the fan, in its order, with room for the disc and a straight way there
// in waste: the old search stops at it, whatever it found before. Most points are told to
// have no such room by a cell of the depth grid, without a query of their own, and the
// clearance grows by at most the distance moved: from a bound at one point of a ray, the
// next points that could not reach `need` are passed over.
std::optional<Point> first_with_room(const Fan& fan, const WasteMap& waste, double need, std::vector<RayWay>& ways) {
  struct Cap {
    double r = 0.0, clearance = INFINITY;  // clearance <= this at radius r
  };
  std::vector<Cap> caps(fan.dirs.size());
  for (size_t ri = 0; ri < fan.radii.size(); ++ri)
    for (size_t t = 0; t < fan.dirs.size(); ++t) {
      RayWay& way = ways[t];
      const double r = fan.radii[ri];
      if (ri >= way.closed_from || caps[t].clearance + (r - caps[t].r + kRoundingMm) < need) continue;
      const Point q = fan.at(ri, t);
      const WasteMap::DepthBounds b = waste.depth_bounds(q, -need);
      caps[t] = {r, -b.lo};
      if (b.lo > -need) continue;  // clearance below need, or material
      const double d = waste.depth(q);
      if (-d < need) continue;
      if (way_in_waste(way, fan, ri, q, d, waste)) return q;
    }
  return std::nullopt;
}

// What the remedy search already knows about the points further out along one ray of its
// fan, from the last point it evaluated there. The distance to the boundary changes by at
// most the distance moved, so
// - a point at depth d in material has material all round it within d: the next points
//   within d are in material too, and would be passed over;
// - a point in waste at clearance c has none above c + t at distance t: while that stays
//   below the best clearance found, no point there could be chosen.
// Skipping those points gives the same remedy as evaluating every one, for a fraction of
// the queries (the sheet of 200 parts spent seconds here: docs/performance.md).
struct RayBound {
  double r = 0.0;               // where the last evaluated point was
  double in_material = -1.0;    // its depth when in material, else < 0
  double clearance = INFINITY;  // its clearance when in waste, else infinite
  bool skips(double r2, double best_clear) const {
    const double moved = r2 - r + kRoundingMm;
    return moved < in_material || clearance + moved < best_clear;
  }
};

// No point has room for the disc: the roomiest point with a straight way out, the first in
// the fan's order among equals. A ray whose way crossed material is tested again at its next
// waste point, so it is closed there, not searched to the end of its reach.
std::optional<Point> roomiest(const Fan& fan, const WasteMap& waste, std::vector<RayWay>& ways, double& best_clear) {
  best_clear = -1;
  std::optional<Point> best;
  std::vector<RayBound> rays(fan.dirs.size());
  for (size_t ri = 0; ri < fan.radii.size(); ++ri) {
    const double r = fan.radii[ri];
    for (size_t t = 0; t < fan.dirs.size(); ++t) {
      RayBound& ray = rays[t];
      RayWay& way = ways[t];
      if (ri >= way.closed_from || ray.skips(r, best_clear)) continue;
      const Point q = fan.at(ri, t);
      const double d = waste.depth(q);
      ray = d >= 0 ? RayBound{r, d, INFINITY} : RayBound{r, -1.0, -d};
      if (d >= 0) {
        way.crossed_material = true;
        continue;
      }
      // In waste, -depth is the clearance (the same nearest-edge query): a point that could
      // not be the roomiest needs no straight-line test, unless the ray may be closed here.
      const bool candidate = -d > best_clear;
      if (!candidate && !way.crossed_material) continue;
      if (!way_in_waste(way, fan, ri, q, d, waste) || !candidate) continue;
      best_clear = -d;
      best = q;
    }
  }
  return best;
}

// Remedy: the nearest point in the same waste (straight there without crossing material)
// with room for a 2*Rmin disc, searched in a fan about the normal; else the roomiest.
void propose_remedy(Unreachable& u, const Curve& c, const WasteMap& waste, double rmin) {
  const Fan fan = remedy_fan(c.point_at(u.s0 + 0.5 * u.length), c.heading_at(u.s0 + 0.5 * u.length), rmin);
  std::vector<RayWay> ways(fan.dirs.size());
  if (const std::optional<Point> room = first_with_room(fan, waste, 2.0 * rmin, ways)) {
    u.pilot_hole = *room;
    u.relief_cut = {fan.from, *room};
    return;
  }
  double best_clear = -1;
  const std::optional<Point> best = roomiest(fan, waste, ways, best_clear);
  if (!best || best_clear <= 0) return;
  u.pilot_hole = *best;
  u.relief_cut = {fan.from, *best};
  u.reason += "; no 2*Rmin disc fits nearby (largest clearance " + std::to_string(static_cast<int>(best_clear)) +
              " mm)";
}

Unreachable stretch_of(int loop, const Curve& c, const CoverageMask& mask, const Stretch& st) {
  const double ds = mask.step;
  Unreachable u;
  u.loop = loop;
  u.s0 = ds * static_cast<double>(st.first);
  u.length = ds * static_cast<double>(st.count);
  // The whole loop: it starts and ends at s0.
  u.s1 = st.count == mask.covered.size() ? u.s0 : c.wrap(u.s0 + u.length);
  const size_t every = std::max<size_t>(1, static_cast<size_t>(1.0 / ds));  // points <= 1 mm apart
  for (size_t j = 0; j <= st.count; j += every) u.points.push_back(c.drawn_point_at(u.s0 + ds * static_cast<double>(j)));
  u.points.push_back(c.drawn_point_at(u.s0 + u.length));
  return u;
}

// Runs work(t) for t = 0 .. threads - 1, t = 0 on the caller's thread and each other on its
// own; rethrows the first thread's exception, in t's order, once all have ended. A share whose
// thread cannot be had (a process or address-space limit: --max-memory) runs on the caller's.
template <class Work>
void side_by_side(size_t threads, Work&& work) {
  std::vector<std::exception_ptr> errors(threads);
  auto run = [&](size_t t) {
    try {
      work(t);
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  size_t started = 1;
  for (; started < threads; ++started) {
    try {
      workers.emplace_back(run, started);
    } catch (const std::system_error&) {
      break;
    }
  }
  run(0);
  for (size_t t = started; t < threads; ++t) run(t);
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

// The uncovered stretches of every loop, in loop order; the loops dealt out in turn.
std::vector<Unreachable> uncovered(const PathCoverage& coverage, const std::vector<LoopToReport>& loops, size_t threads) {
  std::vector<std::vector<Unreachable>> of_loop(loops.size());
  const size_t step = std::clamp<size_t>(threads, 1, std::max<size_t>(1, loops.size()));
  side_by_side(step, [&](size_t t) {
    for (size_t li = t; li < loops.size(); li += step) {
      const Curve& c = *loops[li].curve;
      const CoverageMask mask = coverage.mask(c);
      for (const Stretch& st : uncovered_stretches(mask.covered))
        of_loop[li].push_back(stretch_of(static_cast<int>(li), c, mask, st));
    }
  });
  std::vector<Unreachable> found;
  for (std::vector<Unreachable>& us : of_loop)
    for (Unreachable& u : us) found.push_back(std::move(u));
  return found;
}

// Why each stretch is out of reach, and its remedy; the stretches dealt out in turn, so that
// a run of costly ones (a part's holes, side by side in the list) is shared, each thread but
// the caller's probing its own fork of the map. The sheet of 200 parts spent 0.1 s here, a
// fifth of its plan end to end (docs/performance.md).
void explain(std::vector<Unreachable>& found, const std::vector<LoopToReport>& loops, const WasteMap& waste,
             const PlannerConfig& cfg) {
  const size_t threads = std::clamp<size_t>(cfg.threads, 1, std::max<size_t>(1, found.size()));
  std::vector<WasteMap> forks;
  for (size_t t = 1; t < threads; ++t) forks.push_back(waste.fork());
  side_by_side(threads, [&](size_t t) {
    const WasteMap& map = t == 0 ? waste : forks[t - 1];
    for (size_t i = t; i < found.size(); i += threads) {
      Unreachable& u = found[i];
      const LoopToReport& loop = loops[static_cast<size_t>(u.loop)];
      u.reason = why_unreachable(u, *loop.curve, *loop.sections, cfg.rmin);
      propose_remedy(u, *loop.curve, map, cfg.rmin);
    }
  });
}

}  // namespace

void report_uncovered(Plan& plan, const std::vector<LoopToReport>& loops, const WasteMap& waste) {
  const PlannerConfig& cfg = plan.config;
  const PathCoverage coverage(plan.path, cfg);
  std::vector<Unreachable> found = uncovered(coverage, loops, std::max(1u, cfg.threads));
  explain(found, loops, waste, cfg);
  for (Unreachable& u : found) plan.unreachable.push_back(std::move(u));
}

}  // namespace kerf::planner
