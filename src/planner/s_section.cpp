#include "planner/s_section.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <map>
#include <numbers>

#include "geometry/invariant.hpp"
#include "planner/coverage.hpp"
#include "planner/pass.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {

using geometry::Point;
using geometry::Pose;

namespace {

constexpr double kPi = std::numbers::pi;

// geometry::distance(a, b) > r, decided by the squared distance where that is clearly on
// one side (the relative margin is far above its rounding), by the hypot itself near r.
bool farther_than(Point a, Point b, double r) {
  const double dx = a.x - b.x, dy = a.y - b.y, d2 = dx * dx + dy * dy, r2 = r * r;
  constexpr double kMargin = 1e-9;
  if (d2 > r2 * (1.0 + kMargin)) return true;
  if (d2 < r2 * (1.0 - kMargin)) return false;
  return geometry::distance(a, b) > r;
}

// Chooses branches for one S run (see s_section.hpp). The curve of the run is sampled at a
// fine spacing; a branch covers the fine points its path passes within `cover` of.
class SSolver {
 public:
  SSolver(const SSectionInput& in, const std::vector<BranchAnchor>& anchors, const PlannerConfig& cfg,
          const WasteMap& waste);
  std::vector<AnchoredBranch> solve();

 private:
  struct Candidate {
    size_t origin;
    std::vector<DubinsPath> legs;
    double length;
    // A Dubins word from the origin not built yet (legs empty): most are never tested.
    std::optional<DubinsSolution> unbuilt = std::nullopt;
  };
  // A pose a branch may leave from: of an anchor, or of a chosen branch (parent >= 0).
  struct Origin {
    Pose at;
    size_t anchor, pos;
    long parent = -1;
    size_t parent_pose = 0;
    TrigPose trig = TrigPose(at);
  };
  struct Chosen {
    size_t anchor, pos;
    long parent;
    size_t parent_pose;
    std::vector<DubinsPath> legs;
  };

  double s_of(size_t i) const { return s_begin_ + s_len_ * static_cast<double>(i) / static_cast<double>(steps_); }
  std::vector<Point> path_points(const std::vector<DubinsPath>& legs) const;
  std::vector<size_t> covered_by(const std::vector<Point>& pts) const { return near_polyline(fine_, pts, cover_); }
  void choose(const Candidate& c);
  std::optional<Candidate> first_feasible(std::vector<Candidate>& cands, size_t max_tries) const;
  void dubins_from_origins(const Pose& goal, std::vector<Candidate>& out, double max_turn) const;
  // What a tangent point at s (arc length on the curve) offers: its curvature, its pose,
  // and per direction the pass there, for the first `origins` origins.
  struct TangentPoint {
    double kq = 0.0;
    Pose along;
    std::array<size_t, 2> origins{SIZE_MAX, SIZE_MAX};
    std::array<std::optional<Candidate>, 2> pass;
  };
  TangentPoint& tangent_point(double s);
  const std::optional<Candidate>& pass_at(TangentPoint& tp, double s, int dir);
  std::optional<Candidate> pass_candidate(double s, int dir, double kq, const Pose& along);
  std::vector<Candidate> arcs_to(size_t i) const;
  std::vector<Candidate> candidates_for(size_t i);
  // Tangent points of passes are tried this far apart (mm).
  double pass_stride() const { return std::max(1.0, in_.step / 2.0); }
  void reach_corners();
  void set_cover();
  void cover_the_rest();
  Branch build(size_t ci) const;

  const SSectionInput& in_;
  const PlannerConfig& cfg_;
  const WasteMap& waste_;
  const double cover_, reach_, chord_tol_, stop_cost_, branch_pitch_;
  double s_begin_ = 0.0, s_len_ = 0.0, fine_step_ = 0.0;
  size_t steps_ = 1;
  std::vector<Point> fine_;
  std::vector<bool> done_;
  std::vector<Origin> origins_;
  std::vector<Chosen> chosen_;
  // The circle past a tangent point does not depend on what is chosen: computed once.
  std::map<std::pair<long, int>, DubinsSegment> beyond_at_;
  // Tangent points by their exact s: the same ones come back for every target near them
  // (a target's grid starts at the run's start whenever the run is shorter than the search
  // window), and a pass changes only when origins are added (they only ever are).
  std::map<double, TangentPoint> tangent_points_;
};

SSolver::SSolver(const SSectionInput& in, const std::vector<BranchAnchor>& anchors, const PlannerConfig& cfg,
                 const WasteMap& waste)
    : in_(in),
      cfg_(cfg),
      waste_(waste),
      cover_(tuning::kCoverAim * cfg.coverage_tol),
      reach_(tuning::kBranchReachRmin * cfg.rmin),
      chord_tol_(0.25 * cfg.waste_tol),
      stop_cost_(2.0 * cfg.coverage_tol + tuning::kStopCostMm),
      branch_pitch_(cfg.tooth_pitch < 0 ? in.step : cfg.tooth_pitch) {
  const Curve& curve = *in.curve;
  s_begin_ = in.run.front().s;
  s_len_ = std::fmod(in.run.back().s - s_begin_ + curve.length(), curve.length());
  fine_step_ = 0.5 * cover_;
  steps_ = std::max<size_t>(1, static_cast<size_t>(std::ceil(s_len_ / fine_step_)));
  fine_.resize(steps_ + 1);
  done_.assign(steps_ + 1, false);
  for (size_t i = 0; i <= steps_; ++i) fine_[i] = curve.point_at(s_of(i));
  for (size_t a = 0; a < anchors.size(); ++a)
    for (size_t pos = 0; pos < anchors[a].poses.size(); ++pos) origins_.push_back({anchors[a].poses[pos], a, pos});
}

std::vector<Point> SSolver::path_points(const std::vector<DubinsPath>& legs) const {
  std::vector<Point> pts;
  for (const DubinsPath& leg : legs)
    for (const Pose& p : sample(leg, tuning::kPathSampleStep, chord_tol_)) pts.push_back(p.p);
  return pts;
}

void SSolver::choose(const Candidate& c) {
  const Origin o = origins_[c.origin];
  chosen_.push_back({o.anchor, o.pos, o.parent, o.parent_pose, c.legs});
  const long me = static_cast<long>(chosen_.size()) - 1;
  const std::vector<Pose> poses = branch_poses(c.legs);
  for (size_t k = 1; k + 1 < poses.size(); ++k) origins_.push_back({poses[k], o.anchor, o.pos, me, k});
  for (size_t i : covered_by(path_points(c.legs))) done_[i] = true;
}

// The shortest of `cands` that stays in waste, trying at most `max_tries`.
std::optional<SSolver::Candidate> SSolver::first_feasible(std::vector<Candidate>& cands, size_t max_tries) const {
  std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
  size_t tries = 0;
  for (Candidate& c : cands) {
    if (++tries > max_tries) break;
    if (c.unbuilt) {
      c.legs = {dubins_build(origins_[c.origin].at, cfg_.rmin, *c.unbuilt)};
      c.unbuilt.reset();
    }
    bool ok = true;
    for (const DubinsPath& leg : c.legs) ok = ok && waste_.path_in_waste(leg);
    if (ok) return c;
  }
  return std::nullopt;
}

// Dubins paths from every origin within reach; `max_turn` (rad) drops loops.
void SSolver::dubins_from_origins(const Pose& goal, std::vector<Candidate>& out, double max_turn) const {
  const TrigPose to(goal);
  for (size_t oi = 0; oi < origins_.size(); ++oi) {
    if (farther_than(origins_[oi].at.p, goal.p, reach_)) continue;
    for (const DubinsSolution& w : dubins_solutions_within_turn(origins_[oi].trig, to, cfg_.rmin, max_turn))
      out.push_back({oi, {}, w.length, w});
  }
}

SSolver::TangentPoint& SSolver::tangent_point(double s) {
  auto it = tangent_points_.find(s);
  if (it != tangent_points_.end()) return it->second;
  const Curve& curve = *in_.curve;
  TangentPoint tp;
  tp.kq = curve.curvature_at(s, 0.5 * in_.step);
  if (tp.kq * cfg_.rmin > tuning::kHysteresis) tp.along = {curve.point_at(s), curve.heading_at(s)};
  return tangent_points_.emplace(s, tp).first->second;
}

const std::optional<SSolver::Candidate>& SSolver::pass_at(TangentPoint& tp, double s, int dir) {
  const size_t k = dir > 0 ? 0 : 1;
  if (tp.origins[k] != origins_.size()) {
    tp.pass[k] = pass_candidate(s, dir, tp.kq, tp.along);
    tp.origins[k] = origins_.size();
  }
  return tp.pass[k];
}

// A pass tangent at s in direction dir, if the curve bends towards the material there
// tighter than Rmin: the approach from the nearest origin and the circle past s.
// kq = curve.curvature_at(s, 0.5 * step) (material on the left: + = convex), `along` the
// curve's pose at s.
std::optional<SSolver::Candidate> SSolver::pass_candidate(double s, int dir, double kq, const Pose& along) {
  if (kq * cfg_.rmin <= tuning::kHysteresis) return std::nullopt;
  const Pose at{along.p, along.theta + (dir < 0 ? kPi : 0.0)};
  // A pass that needs more than half a turn to line up is a loop in waste: that stretch is
  // a pilot hole's job, not a branch's.
  std::vector<Candidate> cands;
  dubins_from_origins(at, cands, kPi);
  auto c = first_feasible(cands, tuning::kMaxPassApproaches);
  if (!c) return std::nullopt;
  const auto key = std::make_pair(std::lround(s * 1e3), dir);
  auto it = beyond_at_.find(key);
  if (it == beyond_at_.end()) it = beyond_at_.emplace(key, pass_beyond(at, dir, waste_, cfg_.rmin, cover_)).first;
  const DubinsSegment& beyond = it->second;
  if (beyond.length > 0) {
    c->legs.push_back(as_path(beyond));
    c->length += beyond.length;
  }
  return c;
}

// Candidates for fine point i: the shortest tangent arcs from the origins, and the passes
// whose tangent point is near enough that the circle may still cut point i.
std::vector<SSolver::Candidate> SSolver::arcs_to(size_t i) const {
  const Point q = fine_[i];
  std::vector<Candidate> cands;
  for (size_t oi = 0; oi < origins_.size(); ++oi) {
    if (farther_than(origins_[oi].at.p, q, reach_)) continue;
    if (auto arc = tangent_arc(origins_[oi].at, q, cfg_.rmin)) cands.push_back({oi, {as_path(*arc)}, arc->length});
  }
  std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
  if (cands.size() > tuning::kMaxArcCandidates) cands.resize(tuning::kMaxArcCandidates);
  return cands;
}

std::vector<SSolver::Candidate> SSolver::candidates_for(size_t i) {
  std::vector<Candidate> cands = arcs_to(i);
  const double s_i = s_of(i);
  const double pass_stride = this->pass_stride();
  const double window = tuning::kPassSearchRmin * cfg_.rmin;
  // The widest half-width a pass can have, at the least curvature over the hysteresis (with
  // a margin far above the rounding of `half`): tangent points farther out are skipped
  // before their curvature is computed.
  const double widest = tuning::kPassWindowHalfWidths * std::sqrt(2.0 * cover_ * cfg_.rmin / (tuning::kHysteresis - 1.0)) *
                        (1.0 + 1e-6);
  for (double s = std::max(0.0, s_i - s_begin_ - window); s <= std::min(s_len_, s_i - s_begin_ + window);
       s += pass_stride) {
    if (std::abs(s_begin_ + s - s_i) > widest) continue;
    TangentPoint& tp = tangent_point(s_begin_ + s);
    if (tp.kq * cfg_.rmin <= tuning::kHysteresis) continue;
    const double half = std::sqrt(2.0 * cover_ / (tp.kq - 1.0 / cfg_.rmin));
    if (std::abs(s_begin_ + s - s_i) > tuning::kPassWindowHalfWidths * half) continue;
    for (int dir : {1, -1})
      if (const auto& c = pass_at(tp, s_begin_ + s, dir)) cands.push_back(*c);
  }
  return cands;
}

// Corners first: each reached along the bisector of its waste wedge by a Dubins path, so
// the tip of a cusp is cut exactly and later branches may leave from along its axis.
void SSolver::reach_corners() {
  for (const Sample& sm : in_.run) {
    if (!sm.corner) continue;
    const double bisector = sm.theta_in + 0.5 * std::remainder(sm.theta_out + kPi - sm.theta_in, 2 * kPi);
    std::vector<Candidate> cands;
    dubins_from_origins({sm.p, bisector}, cands, INFINITY);
    if (auto c = first_feasible(cands, cands.size())) {
        choose(*c);
    }
  }
}

// Then a greedy set cover over every pass of the run at once, not from where the run
// starts: each pass with the fine points it covers; repeatedly the one that cuts the most
// new curve per mm of travel (out and back, plus the stop), while it cuts at least a
// saw-tooth pitch of new curve. Passes cut stretches, so the order they are taken in
// decides most of the travel; single arcs, which cut about a millimetre each, are left to
// the sweep (cover_the_rest), which fills what is left.
void SSolver::set_cover() {
  struct Option {
    Candidate c;
    std::vector<size_t> cov;
    double cost;
  };
  std::vector<Option> pool;
  for (double s = 0.0; s <= s_len_; s += pass_stride()) {
    TangentPoint& tp = tangent_point(s_begin_ + s);
    if (tp.kq * cfg_.rmin <= tuning::kHysteresis) continue;
    for (int dir : {1, -1})
      if (auto c = pass_at(tp, s_begin_ + s, dir)) {
        std::vector<size_t> cov = covered_by(path_points(c->legs));
        const double cost = 2.0 * c->length + stop_cost_;
        if (!cov.empty()) pool.push_back({std::move(*c), std::move(cov), cost});
      }
  }
  const size_t min_gain = std::max<size_t>(1, static_cast<size_t>(std::ceil(branch_pitch_ / fine_step_)));
  for (;;) {
    const Option* best = nullptr;
    double best_score = 0.0;
    for (const Option& o : pool) {
      size_t gain = 0;
      for (size_t j : o.cov) gain += done_[j] ? 0 : 1;
      if (gain < min_gain) continue;
      const double score = static_cast<double>(gain) / o.cost;
      if (score > best_score) {
        best_score = score;
        best = &o;
      }
    }
    if (!best) break;
    choose(best->c);
  }
}

// Then greedily: for the first point not yet cut, the feasible branch that cuts the most
// new curve per mm of travel (out and back). Where nothing cuts more than the saw-tooth
// pitch, the next target is a pitch on.
void SSolver::cover_the_rest() {
  for (size_t i = 0; i <= steps_; ++i) {
    if (done_[i]) continue;
    double best_score = -1;
    size_t best_gain = 0;
    std::optional<Candidate> best;
    size_t feasible = 0;
    for (const Candidate& c : candidates_for(i)) {
      if (feasible >= tuning::kMaxFeasibleArcs && c.legs.size() == 1) continue;
      const std::vector<Point> pts = path_points(c.legs);
      if (c.legs.size() == 1 && !waste_.polyline_in_waste(pts)) continue;
      ++feasible;
      const std::vector<size_t> cov = covered_by(pts);
      if (std::find(cov.begin(), cov.end(), i) == cov.end()) continue;
      size_t gain = 0;
      for (size_t j : cov) gain += done_[j] ? 0 : 1;
      const double score = static_cast<double>(gain) / (2.0 * c.length + stop_cost_);
      if (score > best_score) {
        best_score = score;
        best_gain = gain;
        best = c;
      }
    }
    if (!best) continue;
    // A gap shorter than a pitch between stretches already cut is finished, not skipped.
    size_t gap = 0;
    while (i + gap <= steps_ && !done_[i + gap]) ++gap;
    const bool short_gap = i + gap <= steps_ && static_cast<double>(gap) * fine_step_ < branch_pitch_;
    choose(*best);
    if (!short_gap && static_cast<double>(best_gain) * fine_step_ < branch_pitch_) {
      const size_t skip = static_cast<size_t>(branch_pitch_ / fine_step_);
      for (size_t j = i; j <= std::min(steps_, i + skip); ++j) done_[j] = true;
    }
  }
}

Branch SSolver::build(size_t ci) const {
  Branch b{chosen_[ci].legs, in_.section, {}};
  for (size_t cj = ci + 1; cj < chosen_.size(); ++cj)
    if (chosen_[cj].parent == static_cast<long>(ci)) b.subs.push_back({chosen_[cj].parent_pose, build(cj)});
  return b;
}

std::vector<AnchoredBranch> SSolver::solve() {
  reach_corners();
  set_cover();
  cover_the_rest();
  std::vector<AnchoredBranch> out;
  for (size_t ci = 0; ci < chosen_.size(); ++ci)
    if (chosen_[ci].parent < 0) out.push_back({chosen_[ci].anchor, chosen_[ci].pos, build(ci)});
  return out;
}

// A branch leaves from the pose it was planned from, its legs follow each other, and its
// sub-branches leave from poses along it.
void validate_branch(const Branch& b, const Pose& from) {
  KERF_ASSERT(!b.legs.empty(), "a branch moves");
  Pose at = from;
  for (const DubinsPath& leg : b.legs) {
    KERF_ASSERT(geometry::distance(leg.start.p, at.p) <= 1e-6 &&
                    std::abs(geometry::wrap_angle(leg.start.theta - at.theta)) <= 1e-6,
                "a branch's leg starts where the one before it ends");
    at = leg.end;
  }
  if (b.subs.empty()) return;
  const std::vector<Pose> poses = branch_poses(b.legs);
  for (const auto& [idx, sub] : b.subs) {
    KERF_ASSERT(idx < poses.size(), "a sub-branch leaves from a pose of its parent");
    validate_branch(sub, poses[idx]);
  }
}

}  // namespace

std::vector<Pose> branch_poses(const std::vector<DubinsPath>& legs) {
  std::vector<Pose> out;
  for (const DubinsPath& leg : legs) {
    const std::vector<Pose> poses = sample(leg, tuning::kBranchPoseStep, 0.01);
    out.insert(out.end(), poses.begin() + (out.empty() ? 0 : 1), poses.end());
  }
  return out;
}

std::optional<DubinsSegment> tangent_arc(const Pose& from, Point to, double rmin) {
  const Point d = to - from.p;
  const Point t{std::cos(from.theta), std::sin(from.theta)};
  const double ahead = geometry::dot(d, t), left = geometry::cross(t, d);
  if (ahead <= 0) return std::nullopt;
  const double dd = geometry::dot(d, d);
  DubinsSegment seg;
  seg.start = from;
  const double k = 2.0 * left / dd;
  if (std::abs(k) * rmin > 1.0) return std::nullopt;
  if (std::abs(left) <= 1e-12 * std::sqrt(dd)) {
    seg.kind = SegmentKind::Straight;
    seg.length = std::sqrt(dd);
    seg.end = {to, from.theta};
    return seg;
  }
  seg.kind = k > 0 ? SegmentKind::Left : SegmentKind::Right;
  seg.radius = 1.0 / std::abs(k);
  seg.sweep = 2.0 * std::atan2(left, ahead);
  seg.length = std::abs(seg.sweep) * seg.radius;
  const double side = k > 0 ? 1.0 : -1.0;
  seg.centre = from.p + (side * seg.radius) * Point{-t.y, t.x};
  seg.end = {to, from.theta + seg.sweep};
  return seg;
}

std::vector<AnchoredBranch> plan_s_section(const SSectionInput& in, const std::vector<BranchAnchor>& anchors,
                                           const PlannerConfig& cfg, const WasteMap& waste) {
  if (in.run.empty() || anchors.empty()) return {};
  std::vector<AnchoredBranch> out = SSolver(in, anchors, cfg, waste).solve();
  if constexpr (kInvariantsOn)
    for (const AnchoredBranch& b : out) validate_branch(b.branch, anchors[b.anchor].poses[b.pos]);
  return out;
}

void cut_branch(LoopCutter& cut, const Branch& b) {
  PathBuilder& path = cut.path();
  const size_t here = path.kerf_stack().size() - 1;
  KERF_ASSERT(cut.at(b.legs.front().start), "a branch is cut from the pose it was planned from");
  cut.mark(b.section, 0);
  if (b.subs.empty()) {
    for (const DubinsPath& leg : b.legs) path.dubins(leg, MoveKind::S, b.section);
  } else {
    const std::vector<Pose> poses = branch_poses(b.legs);
    for (size_t k = 1; k < poses.size(); ++k) {
      const double ds = geometry::distance(poses[k - 1].p, poses[k].p);
      // Headings wrap at +-pi: the turn between two poses is the wrapped difference.
      const double kappa = ds > 0 ? geometry::wrap_angle(poses[k].theta - poses[k - 1].theta) / ds : 0.0;
      path.step(poses[k], kappa, MoveKind::S, b.section, 1);
      for (const auto& [idx, sub] : b.subs)
        if (idx == k) cut_branch(cut, sub);
    }
  }
  cut.retrace_from(here);
}

}  // namespace kerf::planner
