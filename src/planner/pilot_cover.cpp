#include "planner/pilot_cover.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>

#include "planner/coverage.hpp"
#include "planner/dubins.hpp"
#include "planner/pass.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;
using geometry::Pose;
constexpr double kPi = std::numbers::pi;

using tuning::kMaxHoles;
using tuning::kMinGainMm;

// How the blade gets from a pilot hole to the curve: from the hole's centre along a Dubins
// path, or, when the hole touches the curve, straight from the rim where it touches.
struct Approach {
  Point hole;                      // centre of the drilled hole
  Pose start;                      // where the blade goes in, and its heading
  std::optional<DubinsPath> path;  // none: the blade starts on the curve
  double length() const { return path ? path->length : 0.0; }
};

struct Excursion {
  size_t loop = 0;
  size_t sample = 0;
  int dir = 1;
  Approach approach;
  std::vector<std::pair<size_t, Pose>> follow;  // samples followed after arriving, in order
  std::optional<DubinsSegment> pass;            // or a pass along the circle past the point
  double length = 0.0;
  size_t gain = 0;  // coverage samples newly cut
};

class PilotCover {
 public:
  PilotCover(const PlannerConfig& cfg, const WasteMap& waste, const std::vector<const LoopInput*>& loops, PathBuilder& path)
      : cfg_(cfg), waste_(waste), loops_(loops), path_(path) {}

  std::vector<PilotHole> run() {
    std::vector<PilotHole> holes;
    const std::vector<PathRun> runs = path_.runs();
    const PathCoverage coverage(runs, cfg_);
    std::vector<CoverageMask> masks;
    for (const LoopInput* l : loops_) masks.push_back(coverage.mask(*l->curve));
    const double drill_cost = tuning::kDrillCostRmin * cfg_.rmin;
    while (holes.size() < kMaxHoles) {
      std::optional<Excursion> best;
      double best_score = 0.0;
      for (size_t li = 0; li < loops_.size(); ++li) {
        const CoverageMask& mask = masks[li];
        for (const auto& [k, left] : candidate_samples(li, mask)) {
          for (int dir : {1, -1}) {
            std::optional<Excursion> e = excursion(li, k, dir, mask);
            if (!e) continue;
            const double gain_mm = static_cast<double>(e->gain) * mask.step;
            if (gain_mm < std::min(kMinGainMm, tuning::kMinGainOfStretch * left)) continue;
            const double score = gain_mm / (e->length + drill_cost);
            if (score > best_score) {
              best_score = score;
              best = std::move(e);
            }
          }
        }
      }
      if (!best) break;
      emit(*best);
      mark_covered(masks[best->loop], points_of(*best), cfg_);
      holes.push_back({loops_[best->loop]->loop_id, best->approach.hole, true, best->approach.start.p});
    }
    return holes;
  }

 private:
  const Sample& smp(size_t li, size_t k) const { return loops_[li]->sections->samples[k]; }
  size_t count(size_t li) const { return loops_[li]->sections->samples.size(); }

  Pose pose_of(size_t li, size_t k, int dir) const { return leaving_pose(smp(li, k), dir); }

  // Samples at or next to an uncovered stretch, with the length of that stretch (mm).
  std::vector<std::pair<size_t, double>> candidate_samples(size_t li, const CoverageMask& mask) const {
    std::vector<std::pair<size_t, double>> out;
    const std::vector<bool>& cov = mask.covered;
    const size_t n = count(li);
    const double len = loops_[li]->curve->length(), h = loops_[li]->sections->step;
    std::vector<bool> taken(n, false);
    auto add_stretch = [&](size_t a, size_t cnt) {
      const double s0 = mask.s_of(a), left = mask.step * static_cast<double>(cnt);
      // Every sample from a step before the stretch to a step after it, at most 40.
      std::vector<size_t> ks;
      for (size_t k = 0; k < n; ++k) {
        const double rel = std::fmod(smp(li, k).s - (s0 - h) + 2.0 * len, len);
        if (rel <= left + 2.0 * h) ks.push_back(k);
      }
      const size_t every = std::max<size_t>(1, ks.size() / tuning::kPilotSamplesPerStretch);
      for (size_t i = 0; i < ks.size(); i += every)
        if (!taken[ks[i]]) {
          taken[ks[i]] = true;
          out.push_back({ks[i], left});
        }
    };
    for (const Stretch& st : uncovered_stretches(cov)) add_stretch(st.first, st.count);
    return out;
  }

  // The shortest way in from a pilot hole to arrive at sample k heading dir, cached: it does
  // not depend on what is cut already.
  const std::optional<Approach>& approach_to(size_t li, size_t k, int dir) {
    const auto key = std::make_tuple(li, k, dir);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    const Sample& s = smp(li, k);
    // A corner is arrived at along one of its sides; anything else is joined along the curve.
    const Pose goal = s.corner ? arriving_pose(s, dir) : leaving_pose(s, dir);
    const Point t{std::cos(goal.theta), std::sin(goal.theta)};
    const Point n{std::sin(s.theta_out), -std::cos(s.theta_out)};  // towards waste
    const double c0 = cfg_.pilot_hole_radius;
    // A hole touching the curve here: the blade goes in at the rim, already on the curve.
    // Only along the curve (not at corners), and only where the hole clears the part.
    if (!s.corner) {
      const Point centre = s.p + c0 * n;
      if (-waste_.depth(centre) >= c0 - cfg_.waste_tol) return cache_[key] = Approach{centre, goal, std::nullopt};
    }
    struct Cand {
      double length;
      Pose hole;
      DubinsPath path;
    };
    std::vector<Cand> cands;
    const double backs[] = {0.0, 20.0, 50.0, 100.0, 2.0 * cfg_.rmin};  // mm behind the point
    const double sides[] = {2.0 * c0 + 5.0, 20.0, 50.0};              // mm into waste
    for (double back : backs)
      for (double side : sides) {
        const Point p = s.p - back * t + side * n;
        if (waste_.depth(p) > -c0) continue;  // the hole would cut into the part
        const Point to = s.p - p;
        const double direct = std::atan2(to.y, to.x);
        for (int j = 0; j <= tuning::kPilotHeadings; ++j) {
          const Pose hole{p, j == tuning::kPilotHeadings ? direct : 2.0 * kPi * j / tuning::kPilotHeadings};
          const DubinsPath d = shortest_dubins(hole, goal, cfg_.rmin);
          cands.push_back({d.length, hole, d});
        }
      }
    std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.length < b.length; });
    std::optional<Approach> found;
    size_t tries = 0;
    for (const Cand& c : cands) {
      if (++tries > tuning::kMaxPilotApproaches) break;
      if (waste_.path_in_waste(c.path)) {
        found = Approach{c.hole.p, c.hole, c.path};
        break;
      }
    }
    return cache_[key] = found;
  }

  // In at sample k heading dir, then along the curve while it bends no tighter than Rmin
  // and stays uncut.
  std::optional<Excursion> excursion(size_t li, size_t k, int dir, const CoverageMask& mask) {
    const std::optional<Approach>& a = approach_to(li, k, dir);
    if (!a) return std::nullopt;
    Excursion e;
    e.loop = li;
    e.sample = k;
    e.dir = dir;
    e.approach = *a;
    e.length = a->length();
    const size_t n = count(li);
    const auto uncut_between = [&](double s_from, double s_to) {
      // Any uncut coverage sample between two curve positions (s_to ahead of s_from in dir).
      const double len = loops_[li]->curve->length();
      const double span = std::fmod((s_to - s_from) * dir + 2.0 * len, len);
      for (double u = 0.0; u <= span; u += mask.step) {
        const double s = loops_[li]->curve->wrap(s_from + dir * u);
        const size_t idx = static_cast<size_t>(std::llround(s / mask.step)) % mask.covered.size();
        if (!mask.covered[idx]) return true;
      }
      return false;
    };
    // Along the curve while the blade can follow it, then back to the last stretch still
    // uncut: following cut curve is only worth it on the way to uncut curve.
    const Sample* at = &smp(li, k);
    if (!at->corner && (at->type == SectionType::O || at->type == SectionType::I)) {
      size_t j = k, keep = 0;
      double run = 0.0, kept = 0.0;
      for (size_t steps = 0; steps + 1 < n; ++steps) {
        const size_t next = (j + n + static_cast<size_t>(dir)) % n;
        const Sample& sn = smp(li, next);
        // A corner ends the way: the blade arrives along this side and cannot turn it.
        if (!sn.corner && (sn.type == SectionType::S || sn.type == SectionType::C)) break;
        const Pose arrive = sn.corner ? arriving_pose(sn, dir) : leaving_pose(sn, dir);
        run += geometry::distance(smp(li, j).p, sn.p);
        e.follow.push_back({next, arrive});
        if (uncut_between(smp(li, j).s, sn.s)) {
          keep = e.follow.size();
          kept = run;
        }
        j = next;
        if (sn.corner) break;
      }
      e.follow.resize(keep);
      e.length += kept;
    } else if (!at->corner && at->kappa * cfg_.rmin > tuning::kHysteresis) {
      // Bends towards the material tighter than Rmin: pass along the circle beyond it.
      const DubinsSegment beyond = pass_beyond(pose_of(li, k, dir), dir, waste_, cfg_.rmin, tuning::kCoverAim * cfg_.coverage_tol);
      if (beyond.length > 0) {
        e.pass = beyond;
        e.length += beyond.length;
      }
    }
    CoverageMask scratch = mask;
    e.gain = mark_covered(scratch, points_of(e), cfg_);
    return e;
  }

  std::vector<Point> points_of(const Excursion& e) const {
    std::vector<Point> pts;
    if (e.approach.path)
      for (const Pose& p : sample(*e.approach.path, tuning::kPathSampleStep, 0.25 * cfg_.waste_tol)) pts.push_back(p.p);
    else
      pts.push_back(e.approach.start.p);
    for (const auto& [k, pose] : e.follow) pts.push_back(pose.p);
    if (e.pass)
      for (const Pose& p : sample(as_path(*e.pass), tuning::kPathSampleStep, 0.25 * cfg_.waste_tol)) pts.push_back(p.p);
    return pts;
  }

  void emit(const Excursion& e) {
    path_.begin_cut(e.approach.start);
    if (e.approach.path) path_.dubins(*e.approach.path, MoveKind::Link, -1);
    const LoopInput& l = *loops_[e.loop];
    for (const auto& [k, pose] : e.follow) {
      const Sample& s = smp(e.loop, k);
      path_.step(pose, s.corner ? 0.0 : e.dir * s.kappa, move_kind(s.type), l.sample_section[k], 1);
    }
    if (e.pass) path_.dubins(as_path(*e.pass), MoveKind::S, l.sample_section[e.sample]);
  }

  const PlannerConfig& cfg_;
  const WasteMap& waste_;
  const std::vector<const LoopInput*>& loops_;
  PathBuilder& path_;
  std::map<std::tuple<size_t, size_t, int>, std::optional<Approach>> cache_;
};

}  // namespace

std::vector<PilotHole> cut_from_pilot_holes(const PlannerConfig& cfg, const WasteMap& waste,
                                            const std::vector<const LoopInput*>& loops, PathBuilder& path) {
  return PilotCover(cfg, waste, loops, path).run();
}

}  // namespace kerf::planner
