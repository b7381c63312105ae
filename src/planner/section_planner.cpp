#include "planner/section_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/offset.hpp"
#include "geometry/ring.hpp"
#include "planner/coverage.hpp"
#include "planner/loop_planner.hpp"
#include "planner/pilot_cover.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;
using geometry::Pose;
constexpr double kPi = std::numbers::pi;

struct LoopState {
  Curve curve;
  LoopSections sections;
  LoopInput input;
};

// Coverage: which stretches of each loop the path passes within tolerance of.
void report_uncovered(Plan& plan, const std::vector<LoopState>& loops, const WasteMap& waste) {
  const PlannerConfig& cfg = plan.config;
  for (size_t li = 0; li < loops.size(); ++li) {
    const Curve& c = loops[li].curve;
    const CoverageMask mask = coverage_mask(plan.path, c, cfg);
    const std::vector<bool>& cov = mask.covered;
    const size_t m = cov.size();
    const double ds = mask.step;
    size_t start = m;
    for (size_t k = 0; k < m; ++k)
      if (cov[k]) { start = k; break; }
    auto add = [&](size_t a, size_t count) {
      Unreachable u;
      u.loop = static_cast<int>(li);
      u.s0 = ds * static_cast<double>(a);
      u.length = ds * static_cast<double>(count);
      u.s1 = c.wrap(u.s0 + u.length);
      const size_t every = std::max<size_t>(1, static_cast<size_t>(1.0 / ds));
      for (size_t j = 0; j <= count; j += every) u.points.push_back(c.drawn_point_at(u.s0 + ds * static_cast<double>(j)));
      u.points.push_back(c.drawn_point_at(u.s0 + u.length));
      // Why: the type of the samples in the stretch.
      TypeCounts kinds;
      double tightest_round_waste = 0.0;  // curvature bending round the waste (material on the left)
      const Sample* nearest = nullptr;
      double nearest_d = INFINITY;
      const double mid_s = c.wrap(u.s0 + 0.5 * u.length);
      for (const Sample& s : loops[li].sections.samples) {
        const double rel = std::fmod(s.s - u.s0 + c.length(), c.length());
        if (rel <= u.length) {
          kinds.add(s.type);
          tightest_round_waste = std::max(tightest_round_waste, -s.kappa);
        }
        const double d = std::min(std::abs(s.s - mid_s), c.length() - std::abs(s.s - mid_s));
        if (d < nearest_d) { nearest_d = d; nearest = &s; }
      }
      // A stretch shorter than a sample step holds no sample: the nearest one speaks for it.
      if (kinds.total() == 0 && nearest) {
        kinds.add(nearest->type);
        tightest_round_waste = std::max(tightest_round_waste, -nearest->kappa);
      }
      const bool any_closure = std::any_of(loops[li].sections.samples.begin(), loops[li].sections.samples.end(),
                                           [](const Sample& s) { return s.on_closure; });
      if (!any_closure)
        u.reason = "no 2*Rmin disc fits anywhere on the waste side of this loop: the blade cannot turn there";
      else if (kinds.of(SectionType::S) >= kinds.of(SectionType::I) && kinds.of(SectionType::S) > 0)
        u.reason = "tighter than Rmin inside the closure (S): no branch from a neighbouring cut reaches it";
      else if (kinds.of(SectionType::I) > 0)
        u.reason = "inside the closure (I) with no way in from the waste the cut starts from";
      else
        u.reason = "no loop in waste could reach it (C)";
      // A curve that bends round the waste tighter than Rmin is out of any blade path's reach
      // but a point: say what would cut it.
      if (tightest_round_waste * cfg.rmin > 1.0) {
        const double r = 1.0 / tightest_round_waste;
        u.reason += "; it curves round the waste at radius " + std::to_string(static_cast<int>(std::round(r))) +
                    " mm: a blade with Rmin up to that, or a drill of that radius, cuts it";
      }
      // Remedy: the nearest point in waste with room for a 2*Rmin disc; else the roomiest.
      const Point mid = c.point_at(u.s0 + 0.5 * u.length);
      const double th = c.heading_at(u.s0 + 0.5 * u.length);
      const Point n{std::sin(th), -std::cos(th)};
      const double need = 2.0 * cfg.rmin;
      double best_clear = -1;
      Point best{};
      bool found = false;
      for (double r = 1.0; r <= 6.0 * cfg.rmin && !found; r += std::max(1.0, cfg.rmin / 50)) {
        for (int turn = -8; turn <= 8 && !found; ++turn) {
          const double ang = turn * kPi / 18;
          const Point dir{n.x * std::cos(ang) - n.y * std::sin(ang), n.x * std::sin(ang) + n.y * std::cos(ang)};
          const Point q = mid + r * dir;
          // In the same waste as the stretch: straight there without crossing material.
          if (waste.depth(q) >= 0 || !waste.segment_in_waste(mid, q)) continue;
          const double clear = waste.clearance(q);
          if (clear > best_clear) { best_clear = clear; best = q; }
          if (clear >= need) found = true;
        }
      }
      if (best_clear > 0) {
        u.pilot_hole = best;
        u.relief_cut = {mid, best};
        if (!found) u.reason += "; no 2*Rmin disc fits nearby (largest clearance " +
                                std::to_string(static_cast<int>(best_clear)) + " mm)";
      }
      plan.unreachable.push_back(std::move(u));
    };
    if (start == m) {
      add(0, m);
      plan.unreachable.back().s1 = plan.unreachable.back().s0;
      continue;
    }
    for (size_t i = 0; i < m;) {
      const size_t k = (start + i) % m;
      if (cov[k]) { ++i; continue; }
      size_t len = 0;
      while (len < m && !cov[(k + len) % m]) ++len;
      add(k, len);
      i += len;
    }
  }
}

// The closure's boundary near one loop, for reports: the loop itself where it is on the
// closure, and across inner stretches the envelope of the 2*Rmin disc sliding from the
// last on-closure sample to the next one.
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

}  // namespace

SectionPlanner::SectionPlanner(PlannerConfig config) : config_(config) {
  if (!(config_.rmin > 0) || !std::isfinite(config_.rmin))
    throw std::invalid_argument("Rmin must be a positive number of mm");
  if (!(config_.kerf >= 0) || !std::isfinite(config_.kerf))
    throw std::invalid_argument("kerf width must be zero or a positive number of mm");
}

Plan SectionPlanner::solve(const geometry::Outline& drawing) const {
  Plan plan;
  plan.config = config_;
  plan.target = config_.kerf > 0 ? geometry::offset_into_waste(drawing, 0.5 * config_.kerf) : drawing;
  const geometry::Outline& target = plan.target;
  const WasteMap waste(target, config_.waste_tol);

  // Sections of every loop.
  std::vector<LoopState> loops;
  loops.reserve(target.loops.size());
  for (size_t li = 0; li < target.loops.size(); ++li) {
    const geometry::Loop& loop = target.loops[li];
    // Rounding a reflex vertex stays in waste: only coverage bounds it.
    Curve curve(loop.points, config_.waste_tol, 0.5 * config_.coverage_tol, config_.corner_angle);
    LoopSections secs = make_sections(curve, waste, config_, loop.is_hole());
    loops.push_back({std::move(curve), std::move(secs), {}});
  }
  for (size_t li = 0; li < loops.size(); ++li) {
    LoopState& st = loops[li];
    st.input.loop_id = static_cast<int>(li);
    st.input.curve = &st.curve;
    st.input.sections = &st.sections;
    st.input.sample_section.assign(st.sections.samples.size(), -1);
    for (const auto& run : st.sections.runs) {
      Section s;
      s.id = static_cast<int>(plan.sections.size());
      s.loop = static_cast<int>(li);
      s.type = run.type;
      const auto& smp = st.sections.samples;
      s.s0 = smp[run.first].s;
      const size_t after = (run.last + 1) % smp.size();
      s.s1 = after == run.first ? s.s0 : smp[after].s;
      s.length = std::fmod(s.s1 - s.s0 + 2 * st.curve.length(), st.curve.length());
      if (s.length == 0 && st.sections.runs.size() == 1) s.length = st.curve.length();
      for (size_t k = run.first;; k = (k + 1) % smp.size()) {
        st.input.sample_section[k] = s.id;
        if (k == run.last) break;
      }
      plan.sections.push_back(s);
    }
  }

  for (const LoopState& st : loops) {
    geometry::Polyline b = closure_boundary(st.sections, waste, 2.0 * config_.rmin);
    if (!b.empty()) plan.closure.push_back(std::move(b));
  }

  // Disc centres in open waste: via points for the link search.
  ConnectContext ctx;
  ctx.waste = &waste;
  ctx.rmin = config_.rmin;
  for (const LoopState& st : loops) {
    const auto& smp = st.sections.samples;
    const size_t every = std::max<size_t>(1, smp.size() / 32);
    for (size_t k = 0; k < smp.size(); k += every)
      if (smp[k].on_closure) ctx.via_points.push_back(smp[k].disc_centre);
  }

  LoopPlanner solver(config_, waste, ctx);
  PathBuilder path;
  int next_order = 0;
  LoopBookkeeping book{&plan.sections, &plan.links, &next_order};

  // Parts in greedy nearest order; holes first, each from a pilot hole inside it.
  std::vector<bool> part_done(target.parts.size(), false);
  bool blade_outside = false;  // the blade ended an outer boundary and may travel in waste
  for (size_t count = 0; count < target.parts.size(); ++count) {
    size_t best = target.parts.size();
    double best_d = INFINITY;
    for (size_t p = 0; p < target.parts.size(); ++p) {
      if (part_done[p]) continue;
      const auto& ring = target.loops[target.parts[p].outer].points;
      const double d = path.empty() ? static_cast<double>(p) : geometry::distance(path.pose().p, ring.front());
      if (d < best_d) { best_d = d; best = p; }
    }
    part_done[best] = true;
    const geometry::Part& part = target.parts[best];
    std::vector<int> order = part.holes;
    order.push_back(part.outer);
    for (int li : order) {
      LoopState& st = loops[li];
      const bool hole = target.loops[li].is_hole();
      auto reach = [&](const Pose& start) {
        if (hole) {
          // A pilot hole at the centre of the reorientation disc of the start sample; the
          // blade goes in there with whichever heading gives the shortest way to the start.
          const auto& smp = st.sections.samples;
          auto it = std::find_if(smp.begin(), smp.end(), [&](const Sample& s) {
            return s.on_closure && geometry::distance(s.p, start.p) < 1e-9;
          });
          const Point pilot = it != smp.end() ? it->disc_centre : start.p;
          std::optional<Connection> best_c;
          double best_h = 0;
          for (int k = 0; k < tuning::kPilotHeadings; ++k) {
            const double th = 2.0 * kPi * k / tuning::kPilotHeadings;
            const Connection c = connect({pilot, th}, start, ctx, ConnectLevel::Single);
            if (c.ok && (!best_c || c.length < best_c->length)) { best_c = c; best_h = th; }
          }
          for (int k = 0; k < tuning::kPilotHeadingsFull && !best_c; ++k) {
            const double th = 2.0 * kPi * k / tuning::kPilotHeadingsFull;
            const Connection c = connect({pilot, th}, start, ctx, ConnectLevel::Full);
            if (c.ok) { best_c = c; best_h = th; }
          }
          if (!best_c) return false;
          path.begin_cut({pilot, best_h});
          for (const DubinsPath& leg : best_c->legs) path.dubins(leg, MoveKind::Link, -1);
          plan.pilot_holes.push_back({static_cast<int>(li), pilot, true, pilot});
          Link l;
          l.id = static_cast<int>(plan.links.size());
          l.kind = LinkKind::Pilot;
          l.length = best_c->length;
          plan.links.push_back(l);
          return true;
        }
        if (blade_outside && !path.empty()) {
          const Connection c = connect(path.pose(), start, ctx);
          if (c.ok) {
            for (const DubinsPath& leg : c.legs) path.dubins(leg, MoveKind::Link, -1);
            Link l;
            l.id = static_cast<int>(plan.links.size());
            l.kind = LinkKind::Travel;
            l.length = c.length;
            plan.links.push_back(l);
            return true;
          }
        }
        path.begin_cut(start);
        return true;
      };
      const LoopOutcome outcome = solver.plan(st.input, path, book, reach);
      blade_outside = !hole && outcome == LoopOutcome::Planned;
      if (outcome == LoopOutcome::NoEntry)
        plan.warnings.push_back("loop " + std::to_string(li) + (hole ? " (hole)" : "") +
                                (config_.pilot_holes == PilotHoles::Auto ? ": no room for a 2*Rmin disc; left to pilot holes"
                                                                         : ": no room for a 2*Rmin disc; not cut"));
    }
  }

  if (config_.pilot_holes == PilotHoles::Auto) {
    std::vector<PilotLoop> pilot_loops;
    for (size_t li = 0; li < loops.size(); ++li)
      pilot_loops.push_back({static_cast<int>(li), &loops[li].curve, &loops[li].sections, &loops[li].input.sample_section});
    for (const PilotHole& h : cut_from_pilot_holes(config_, waste, pilot_loops, path)) plan.pilot_holes.push_back(h);
  }
  path.end_cut();
  plan.path = path.runs();
  // Sections first cut from a pilot hole take their place in the order now.
  for (const PathRun& r : plan.path)
    if (r.section >= 0 && plan.sections[static_cast<size_t>(r.section)].order < 0) {
      Section& s = plan.sections[static_cast<size_t>(r.section)];
      s.order = next_order++;
      s.direction = s.type == SectionType::S ? 0 : r.direction;
    }
  report_uncovered(plan, loops, waste);
  plan.status = plan.unreachable.empty() ? PlanStatus::Complete : PlanStatus::Incomplete;
  return plan;
}

}  // namespace kerf::planner
