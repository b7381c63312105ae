#include "planner/unreachable.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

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

// What the remedy search already knows about the points further out along one ray of its
// fan, from the last point it evaluated there. The distance to the boundary changes by at
// most the distance moved, so
// - a point at depth d in material has material all round it within d: the next points
//   within d are in material too, and would be passed over;
// - a point in waste at clearance c has none above c + t at distance t: while that stays
//   below the best clearance found, no point there could be chosen.
// - once the straight way out to a point crosses material, the way to every point beyond
//   crosses the same material: the ray is closed.
// Skipping those points gives the same remedy as evaluating every one, for a fraction of
// the queries (the sheet of 200 parts spent seconds here: docs/performance.md).
struct RayBound {
  double r = 0.0;               // where the last evaluated point was
  double in_material = -1.0;    // its depth when in material, else < 0
  double clearance = INFINITY;  // its clearance when in waste, else infinite
  bool closed = false;
  // kRoundingMm keeps the bounds clear of the distance query's rounding.
  static constexpr double kRoundingMm = 1e-9;
  bool skips(double r2, double best_clear) const {
    const double moved = r2 - r + kRoundingMm;
    return closed || moved < in_material || clearance + moved < best_clear;
  }
};

// Remedy: the nearest point in the same waste (straight there without crossing material)
// with room for a 2*Rmin disc, searched in a fan about the normal; else the roomiest.
void propose_remedy(Unreachable& u, const Curve& c, const WasteMap& waste, double rmin) {
  const Point mid = c.point_at(u.s0 + 0.5 * u.length);
  const double th = c.heading_at(u.s0 + 0.5 * u.length);
  const Point n{std::sin(th), -std::cos(th)};
  const double need = 2.0 * rmin;
  double best_clear = -1;
  Point best{};
  bool found = false;
  const double step = std::max(1.0, rmin / tuning::kRemedyStepsPerRmin);
  std::vector<RayBound> rays(2 * tuning::kRemedyFanSteps + 1);
  for (double r = 1.0; r <= tuning::kRemedyReachRmin * rmin && !found; r += step) {
    for (int turn = -tuning::kRemedyFanSteps; turn <= tuning::kRemedyFanSteps && !found; ++turn) {
      RayBound& ray = rays[static_cast<size_t>(turn + tuning::kRemedyFanSteps)];
      if (ray.skips(r, best_clear)) continue;
      const double ang = turn * tuning::kRemedyFanStep;
      const Point dir{n.x * std::cos(ang) - n.y * std::sin(ang), n.x * std::sin(ang) + n.y * std::cos(ang)};
      const Point q = mid + r * dir;
      const double d = waste.depth(q);
      ray = d >= 0 ? RayBound{r, d, INFINITY} : RayBound{r, -1.0, -d};
      // In waste, -depth is the clearance (the same nearest-edge query): a point that could
      // neither be the roomiest nor have room for the disc needs no straight-line test.
      if (d >= 0 || (-d <= best_clear && -d < need)) continue;
      if (!waste.segment_in_waste(mid, q)) {
        ray.closed = true;
        continue;
      }
      const double clear = -d;
      if (clear > best_clear) {
        best_clear = clear;
        best = q;
      }
      if (clear >= need) found = true;
    }
  }
  if (best_clear <= 0) return;
  u.pilot_hole = best;
  u.relief_cut = {mid, best};
  if (!found)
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

}  // namespace

void report_uncovered(Plan& plan, const std::vector<LoopToReport>& loops, const WasteMap& waste) {
  const PlannerConfig& cfg = plan.config;
  const PathCoverage coverage(plan.path, cfg);
  for (size_t li = 0; li < loops.size(); ++li) {
    const Curve& c = *loops[li].curve;
    const CoverageMask mask = coverage.mask(c);
    for (const Stretch& st : uncovered_stretches(mask.covered)) {
      Unreachable u = stretch_of(static_cast<int>(li), c, mask, st);
      u.reason = why_unreachable(u, c, *loops[li].sections, cfg.rmin);
      propose_remedy(u, c, waste, cfg.rmin);
      plan.unreachable.push_back(std::move(u));
    }
  }
}

}  // namespace kerf::planner
