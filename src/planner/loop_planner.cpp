#include "planner/loop_planner.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include "planner/coverage.hpp"
#include "planner/pass.hpp"

namespace kerf::planner {
namespace {

using geometry::Point;
using geometry::Pose;
constexpr double kPi = std::numbers::pi;

// A branch (paper IV.D, S sections): an arc of radius >= Rmin, or a line, tangent to a
// pose of a neighbouring trajectory and ending on the target point.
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

// Poses along a branch at which sub-branches may leave (the same sampling for planning and
// for cutting, so positions agree).
constexpr double kBranchPoseStep = 2.0;

// A branch (paper IV.D, S sections): legs driven one after the other from a pose of a
// neighbouring trajectory, then retraced. Either a single tangent arc ending on the curve,
// or a pass: a Dubins approach onto a circle of radius Rmin tangent to the curve, followed
// past the tangent point for as long as it stays in waste.
struct Branch {
  std::vector<DubinsPath> legs;
  int section = -1;
  // Branches leaving from this one's trajectory, by index into branch_poses(legs): a blade
  // that has cut into a thin wedge can reach its sides from there.
  std::vector<std::pair<size_t, Branch>> subs;
};

std::vector<Pose> branch_poses(const std::vector<DubinsPath>& legs) {
  std::vector<Pose> out;
  for (const DubinsPath& leg : legs) {
    const std::vector<Pose> poses = sample(leg, kBranchPoseStep, 0.01);
    out.insert(out.end(), poses.begin() + (out.empty() ? 0 : 1), poses.end());
  }
  return out;
}

// One tail: the stretch from the last on-closure sample into a dead end next to an S run.
struct Tail {
  std::vector<size_t> samples;  // from where the tail starts towards the S run
  int dir = 1;
  size_t junction = 0;          // position in `samples` of the last on-closure sample
  std::map<size_t, std::vector<Branch>> branches;  // by position in `samples`
};

struct Chain {
  std::vector<size_t> seq;  // forward along the loop, from after one S run to before the next
  bool reachable = false;
  size_t ja = 0, jb = 0;    // positions in seq of the first and last on-closure samples
  Tail tail_a, tail_b;      // tail_a runs backwards from ja, tail_b forwards from jb
};

class Solver {
 public:
  Solver(const LoopInput& in, const PlannerConfig& cfg, const WasteMap& waste,
         const ConnectContext& ctx, PathBuilder& path, const LoopBookkeeping& book)
      : in_(in), smp_(in.sections->samples), cfg_(cfg), waste_(waste), ctx_(ctx), path_(path),
        book_(book), n_(smp_.size()), h_(in.sections->step),
        branch_pitch_(cfg.tooth_pitch < 0 ? in.sections->step : cfg.tooth_pitch) {}

  Pose pose_of(size_t k, int dir) const {
    const Sample& s = smp_[k];
    return {s.p, dir > 0 ? s.theta_out : s.theta_in + kPi};
  }

  void mark(int section, int dir) {
    if (section < 0) return;
    Section& s = (*book_.sections)[section];
    if (s.order < 0) {
      s.order = (*book_.next_order)++;
      s.direction = s.type == SectionType::S ? 0 : dir;
    }
  }

  void step_to(size_t k, int dir) {
    const int sec = in_.sample_section[k];
    path_.step(pose_of(k, dir), dir * smp_[k].kappa, move_kind(smp_[k].type), sec, 1);
    mark(sec, dir);
  }

  // Straight from where the blade is (no backing up): the way into a tail.
  bool link(const Pose& to, MoveKind kind, int section) {
    const Connection c = connect(path_.pose(), to, ctx_);
    if (!c.ok) return false;
    for (const DubinsPath& leg : c.legs) path_.dubins(leg, kind, section);
    return true;
  }

  // A link that may first reverse along kerf just cut (`history`: ascending step indices of
  // a retraceable stretch ending where the blade is): a blade facing into a dead end, or
  // just past a touch, backs out along its own cut before it turns. Candidates are tried
  // in order of a lower bound (back-up distance plus the shortest Dubins length).
  bool link_backing_up(const Pose& to, MoveKind kind, int section, int from_section, bool record,
                       const std::vector<size_t>& history) {
    struct Cand {
      size_t j;
      double back, bound;
    };
    std::vector<Cand> cands;
    const bool usable = !history.empty() &&
                        geometry::distance(path_.pose().p, path_.pose_at(history.back()).p) < 1e-9;
    if (usable) {
      const double max_back = 4.0 * cfg_.rmin, stride = std::max(cfg_.rmin / 16.0, 1e-3);
      double back = 0.0, last_added = -INFINITY;
      for (size_t j = history.size(); j-- > 0;) {
        if (j + 1 < history.size())
          back += geometry::distance(path_.pose_at(history[j]).p, path_.pose_at(history[j + 1]).p);
        if (back > max_back) break;
        if (back - last_added >= stride || j == 0) {
          cands.push_back({j, back, back + shortest_dubins_length(path_.pose_at(history[j]), to, cfg_.rmin)});
          last_added = back;
        }
      }
      std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.bound < b.bound; });
    }
    double best_total = INFINITY;
    std::optional<Cand> best;
    Connection best_c;
    for (const Cand& c : cands) {
      if (c.bound >= best_total) break;
      const Connection conn = connect(path_.pose_at(history[c.j]), to, ctx_, ConnectLevel::Single);
      if (conn.ok && c.back + conn.length < best_total) {
        best_total = c.back + conn.length;
        best = c;
        best_c = conn;
      }
    }
    if (!best) {
      // Nothing simple: the full search from where the blade is.
      best_c = connect(path_.pose(), to, ctx_, ConnectLevel::Full);
      if (!best_c.ok) return false;
    } else if (best->j + 1 < history.size()) {
      std::vector<size_t> idx(history.begin() + static_cast<std::ptrdiff_t>(best->j), history.end());
      path_.reverse_along(idx);
    }
    for (const DubinsPath& leg : best_c.legs) path_.dubins(leg, kind, section);
    if (record && best_c.kind != "direct") {
      Link l;
      l.id = static_cast<int>(book_.links->size());
      l.kind = best_c.kind;
      l.from_section = from_section;
      l.to_section = section < 0 ? to_section_hint_ : section;
      l.length = best_c.length;
      book_.links->push_back(l);
    }
    return true;
  }

  // C sections: tangent touches (each covers the curve within the coverage tolerance)
  // joined by Dubins loops in waste; corners are touched exactly, arriving along one edge
  // and leaving along the other.
  bool convex_run(const std::vector<size_t>& cs, std::optional<size_t> next, int dir) {
    struct Touch {
      Pose entry, exit;
      bool corner;
    };
    std::vector<Touch> touches;
    std::optional<std::pair<Pose, double>> line;  // last straight touch and its half-length
    const double cover = 0.8 * cfg_.coverage_tol;
    const Pose current = path_.pose();
    line = std::make_pair(current, 0.0);
    for (size_t k : cs) {
      const Sample& s = smp_[k];
      if (s.corner) {
        const Pose in = pose_of(k, dir);
        const double arrive = dir > 0 ? s.theta_in : s.theta_out + kPi;
        touches.push_back({{s.p, arrive}, in, true});
        line.reset();
        continue;
      }
      const Pose at = pose_of(k, dir);
      const Point t{std::cos(at.theta), std::sin(at.theta)};
      if (line) {
        const Point lt{std::cos(line->first.theta), std::sin(line->first.theta)};
        const Point d = s.p - line->first.p;
        if (std::abs(geometry::cross(lt, d)) <= cover && geometry::dot(lt, d) <= line->second + 1e-9 &&
            geometry::dot(lt, d) >= -line->second - 1e-9)
          continue;
      }
      const double r = 1.0 / std::max(std::abs(s.kappa), 1e-9);
      double half = std::min(std::sqrt(2.0 * r * cover), 3.0 * h_);
      while (half > 1e-3 && !waste_.segment_in_waste(s.p - half * t, s.p + half * t)) half *= 0.5;
      if (half <= 1e-3) half = 0.0;
      touches.push_back({{s.p - half * t, at.theta}, {s.p + half * t, at.theta}, false});
      line = std::make_pair(at, half);
    }
    const int sec = in_.sample_section[cs.front()];
    mark(sec, dir);
    for (const Touch& tch : touches) {
      if (!link_backing_up(tch.entry, MoveKind::C, sec, sec, false, path_.kerf_stack())) continue;
      if (tch.corner) {
        link_backing_up(tch.exit, MoveKind::C, sec, sec, false, path_.kerf_stack());
      } else if (geometry::distance(tch.entry.p, tch.exit.p) > 0) {
        path_.step(tch.exit, 0.0, MoveKind::C, sec, 1);
      }
    }
    if (!next) return true;
    const int next_sec = in_.sample_section[*next];
    if (!link_backing_up(pose_of(*next, dir), move_kind(smp_[*next].type), next_sec, sec, false,
                         path_.kerf_stack()))
      return false;
    mark(next_sec, dir);
    return true;
  }

  // Follows samples seq[0..] in direction dir; the blade is at pose_of(seq[0], dir).
  // Returns how many samples were reached (stops where a C loop cannot be closed).
  size_t follow(const std::vector<size_t>& seq, int dir) {
    size_t i = 1;
    while (i < seq.size()) {
      const size_t k = seq[i];
      if (smp_[k].type != SectionType::C) {
        step_to(k, dir);
        ++i;
        continue;
      }
      size_t i2 = i;
      while (i2 + 1 < seq.size() && smp_[seq[i2 + 1]].type == SectionType::C) ++i2;
      std::vector<size_t> cs(seq.begin() + static_cast<std::ptrdiff_t>(i),
                             seq.begin() + static_cast<std::ptrdiff_t>(i2) + 1);
      std::optional<size_t> next;
      if (i2 + 1 < seq.size()) next = seq[i2 + 1];
      if (!convex_run(cs, next, dir)) return i;
      i = i2 + (next ? 2 : 1);
    }
    return seq.size();
  }

  // One branch out and back; its sub-branches are cut on the way out.
  template <class Retrace>
  void cut_branch(const Branch& b, const Retrace& retrace_from) {
    const size_t here = path_.kerf_stack().size() - 1;
    mark(b.section, 0);
    if (b.subs.empty()) {
      for (const DubinsPath& leg : b.legs) path_.dubins(leg, MoveKind::S, b.section);
    } else {
      const std::vector<Pose> poses = branch_poses(b.legs);
      for (size_t k = 1; k < poses.size(); ++k) {
        const double ds = geometry::distance(poses[k - 1].p, poses[k].p);
        const double kappa = ds > 0 ? (poses[k].theta - poses[k - 1].theta) / ds : 0.0;
        path_.step(poses[k], kappa, MoveKind::S, b.section, 1);
        for (const auto& [idx, sub] : b.subs)
          if (idx == k) cut_branch(sub, retrace_from);
      }
    }
    retrace_from(here);
  }

  // A dead end: forward along the tail with its branches, then back to the junction.
  void run_tail(const Tail& tail) {
    if (tail.samples.empty()) return;
    const Pose start = pose_of(tail.samples.front(), tail.dir);
    if (geometry::distance(path_.pose().p, start.p) > 1e-9 ||
        std::abs(std::remainder(path_.pose().theta - start.theta, 2 * kPi)) > 1e-9) {
      if (!link(start, move_kind(smp_[tail.samples.front()].type), in_.sample_section[tail.samples.front()]))
        return;
    }
    // Everything pushed on the kerf stack from here on is retraced at the end.
    const size_t base = path_.kerf_stack().size() - 1;
    auto retrace_from = [&](size_t from) {
      const auto& st = path_.kerf_stack();
      path_.reverse_along(std::vector<size_t>(st.begin() + static_cast<std::ptrdiff_t>(from), st.end()));
    };
    auto branches_at = [&](size_t pos) {
      auto it = tail.branches.find(pos);
      if (it == tail.branches.end()) return;
      for (const Branch& b : it->second) cut_branch(b, retrace_from);
    };
    branches_at(0);
    for (size_t i = 1; i < tail.samples.size(); ++i) {
      step_to(tail.samples[i], tail.dir);
      branches_at(i);
    }
    retrace_from(base);
    last_section_ = in_.sample_section[tail.samples.front()];
  }

  // Branches for the S run between two tails, chosen greedily: for the first point not yet
  // cut, the feasible branch that cuts the most new curve per mm of travel (out and back).
  // Branches leave from poses of either tail or of branches already chosen (sub-branches).
  // Candidates: a corner is reached along the bisector of its waste wedge (a Dubins path);
  // any point by a single arc tangent to a pose and ending on it; and a stretch that bends
  // towards the material tighter than Rmin by a pass along the circle of radius Rmin tangent
  // to it, which clears the curve on both sides of the tangent point and so cuts a long
  // stretch at once. Where nothing cuts more than the saw-tooth pitch, the next target is a
  // pitch on; what stays uncovered is reported by the coverage pass.
  void plan_branches(const LoopSections::Run& run, Tail* before, Tail* after) {
    const Curve& curve = *in_.curve;
    const double s_begin = smp_[run.first].s;
    const double s_len = std::fmod(smp_[run.last].s - s_begin + curve.length(), curve.length());
    const double cover = 0.8 * cfg_.coverage_tol;
    const double reach = 3.0 * cfg_.rmin;
    const double chord_tol = 0.25 * cfg_.waste_tol;
    const int sec = in_.sample_section[run.first];
    const double stop_cost = 2.0 * cfg_.coverage_tol + 10.0;  // a stop and a reversal, in mm

    // The curve of the run at a fine spacing, and which of it is cut.
    const double fine = 0.5 * cover;
    const size_t steps = std::max<size_t>(1, static_cast<size_t>(std::ceil(s_len / fine)));
    auto s_of = [&](size_t i) { return s_begin + s_len * static_cast<double>(i) / static_cast<double>(steps); };
    std::vector<Point> pts_fine(steps + 1);
    std::vector<bool> done(steps + 1, false);
    for (size_t i = 0; i <= steps; ++i) pts_fine[i] = curve.point_at(s_of(i));
    // Fine points within `cover` of a sampled path.
    auto covered_by = [&](const std::vector<Point>& pts) { return near_polyline(pts_fine, pts, cover); };

    // Chosen branches, as a forest: roots leave from a tail pose, the others from a pose of
    // their parent.
    struct Chosen {
      Tail* tail;
      size_t pos;
      long parent;
      size_t parent_pose;
      std::vector<DubinsPath> legs;
      std::vector<Pose> poses;  // branch_poses(legs)
    };
    std::vector<Chosen> chosen;
    struct Origin {
      Pose at;
      Tail* tail;
      size_t pos;
      long parent = -1;  // index into chosen, or -1 for a tail pose
      size_t parent_pose = 0;
    };
    std::vector<Origin> origins;
    for (Tail* tail : {before, after}) {
      if (!tail) continue;
      for (size_t pos = 0; pos < tail->samples.size(); ++pos)
        origins.push_back({pose_of(tail->samples[pos], tail->dir), tail, pos});
    }
    struct Candidate {
      size_t origin;
      std::vector<DubinsPath> legs;
      double length;
    };
    auto path_points = [&](const std::vector<DubinsPath>& legs) {
      std::vector<Point> pts;
      for (const DubinsPath& leg : legs)
        for (const Pose& p : sample(leg, 5.0, chord_tol)) pts.push_back(p.p);
      return pts;
    };
    auto choose = [&](const Candidate& c) {
      const Origin o = origins[c.origin];
      chosen.push_back({o.tail, o.pos, o.parent, o.parent_pose, c.legs, branch_poses(c.legs)});
      const long me = static_cast<long>(chosen.size()) - 1;
      const std::vector<Pose>& poses = chosen.back().poses;
      for (size_t k = 1; k + 1 < poses.size(); ++k) origins.push_back({poses[k], o.tail, o.pos, me, k});
      for (size_t i : covered_by(path_points(c.legs))) done[i] = true;
    };
    // The shortest of `cands` that stays in waste, trying at most `max_tries`.
    auto first_feasible = [&](std::vector<Candidate>& cands, size_t max_tries) -> std::optional<Candidate> {
      std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
      size_t tries = 0;
      for (const Candidate& c : cands) {
        if (++tries > max_tries) break;
        bool ok = true;
        for (const DubinsPath& leg : c.legs) ok = ok && waste_.path_in_waste(leg);
        if (ok) return c;
      }
      return std::nullopt;
    };
    // Dubins paths from every origin within reach; `max_turn` (rad) drops loops.
    auto dubins_from_origins = [&](const Pose& goal, std::vector<Candidate>& out, double max_turn) {
      for (size_t oi = 0; oi < origins.size(); ++oi) {
        if (geometry::distance(origins[oi].at.p, goal.p) > reach) continue;
        for (const DubinsPath& p : words_for(origins[oi].at, goal)) {
          double turn = 0.0;
          for (const DubinsSegment& seg : p.segments) turn += std::abs(seg.sweep);
          if (turn <= max_turn) out.push_back({oi, {p}, p.length});
        }
      }
    };

    // Corners first: each reached along the bisector of its waste wedge by a Dubins path, so
    // the tip of a cusp is cut exactly and later branches may leave from along its axis.
    for (size_t k = run.first;; k = (k + 1) % n_) {
      const Sample& sm = smp_[k];
      if (sm.corner) {
        const double bisector = sm.theta_in + 0.5 * std::remainder(sm.theta_out + kPi - sm.theta_in, 2 * kPi);
        std::vector<Candidate> cands;
        dubins_from_origins({sm.p, bisector}, cands, INFINITY);
        if (auto c = first_feasible(cands, cands.size())) choose(*c);
      }
      if (k == run.last) break;
    }

    // Passes tangent at s in direction dir, if the curve bends towards the material there
    // tighter than Rmin: the approach from the nearest origin and the circle past s.
    // The circle past a tangent point does not depend on what is chosen: computed once.
    std::map<std::pair<long, int>, DubinsSegment> beyond_at;
    auto pass_candidate = [&](double s, int dir) -> std::optional<Candidate> {
      const double kq = curve.curvature_at(s, 0.5 * h_);  // material on the left: + = convex
      if (kq * cfg_.rmin <= 1.02) return std::nullopt;
      const Pose at{curve.point_at(s), curve.heading_at(s) + (dir < 0 ? kPi : 0.0)};
      // A pass that needs more than half a turn to line up is a loop in waste: that
      // stretch is a pilot hole's job, not a branch's.
      std::vector<Candidate> cands;
      dubins_from_origins(at, cands, kPi);
      auto c = first_feasible(cands, 8);
      if (!c) return std::nullopt;
      const auto key = std::make_pair(std::lround(s * 1e3), dir);
      auto it = beyond_at.find(key);
      if (it == beyond_at.end()) it = beyond_at.emplace(key, pass_beyond(at, dir, waste_, cfg_.rmin, cover)).first;
      const DubinsSegment& beyond = it->second;
      if (beyond.length > 0) {
        c->legs.push_back(as_path(beyond));
        c->length += beyond.length;
      }
      return c;
    };

    const double pass_stride = std::max(1.0, h_ / 2.0);
    for (size_t i = 0; i <= steps; ++i) {
      if (done[i]) continue;
      const Point q = pts_fine[i];
      std::vector<Candidate> cands;
      for (size_t oi = 0; oi < origins.size(); ++oi) {
        if (geometry::distance(origins[oi].at.p, q) > reach) continue;
        if (auto arc = tangent_arc(origins[oi].at, q, cfg_.rmin)) cands.push_back({oi, {as_path(*arc)}, arc->length});
      }
      std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
      if (cands.size() > 96) cands.resize(96);
      const double s_i = s_of(i);
      // Passes whose tangent point is near enough that the circle may still cut point i.
      for (double s = std::max(0.0, s_i - s_begin - 2.0 * cfg_.rmin); s <= std::min(s_len, s_i - s_begin + 2.0 * cfg_.rmin);
           s += pass_stride) {
        const double kq = curve.curvature_at(s_begin + s, 0.5 * h_);
        if (kq * cfg_.rmin <= 1.02) continue;
        const double half = std::sqrt(2.0 * cover / (kq - 1.0 / cfg_.rmin));
        if (std::abs(s_begin + s - s_i) > 1.5 * half) continue;
        for (int dir : {1, -1})
          if (auto c = pass_candidate(s_begin + s, dir)) cands.push_back(std::move(*c));
      }
      double best_score = -1;
      size_t best_gain = 0;
      std::optional<Candidate> best;
      size_t feasible = 0;
      for (const Candidate& c : cands) {
        if (feasible >= 24 && c.legs.size() == 1) continue;
        const std::vector<Point> pts = path_points(c.legs);
        if (c.legs.size() == 1 && !waste_.polyline_in_waste(pts)) continue;
        ++feasible;
        const std::vector<size_t> cov = covered_by(pts);
        if (std::find(cov.begin(), cov.end(), i) == cov.end()) continue;
        size_t gain = 0;
        for (size_t j : cov) gain += done[j] ? 0 : 1;
        const double score = static_cast<double>(gain) / (2.0 * c.length + stop_cost);
        if (score > best_score) {
          best_score = score;
          best_gain = gain;
          best = c;
        }
      }
      if (!best) continue;
      choose(*best);
      // A branch that cuts less than a pitch: skip on a pitch (saw-tooth).
      if (static_cast<double>(best_gain) * fine < branch_pitch_) {
        const size_t skip = static_cast<size_t>(branch_pitch_ / fine);
        for (size_t j = i; j <= std::min(steps, i + skip); ++j) done[j] = true;
      }
    }

    // Hand the forest to the tails.
    std::function<Branch(size_t)> build = [&](size_t ci) {
      Branch b{chosen[ci].legs, sec, {}};
      for (size_t cj = ci + 1; cj < chosen.size(); ++cj)
        if (chosen[cj].parent == static_cast<long>(ci)) b.subs.push_back({chosen[cj].parent_pose, build(cj)});
      return b;
    };
    for (size_t ci = 0; ci < chosen.size(); ++ci)
      if (chosen[ci].parent < 0) chosen[ci].tail->branches[chosen[ci].pos].push_back(build(ci));
  }

  std::vector<DubinsPath> words_for(const Pose& from, const Pose& to) const {
    std::vector<DubinsPath> out;
    for (DubinsWord w : kAllDubinsWords)
      if (auto p = dubins_path(from, to, cfg_.rmin, w)) out.push_back(*p);
    return out;
  }

  LoopOutcome run(const std::function<bool(const Pose&)>& reach) {
    bool any_on = false, any_s = false;
    for (const Sample& s : smp_) {
      any_on |= s.on_closure;
      any_s |= s.type == SectionType::S;
    }
    if (!any_on) return LoopOutcome::NoEntry;
    if (!any_s) return cyclic(reach);

    // Chains: maximal stretches without S samples, in loop order.
    std::vector<Chain> chains;
    std::vector<LoopSections::Run> s_runs;
    const auto& runs = in_.sections->runs;
    size_t first_s = 0;
    while (runs[first_s].type != SectionType::S) ++first_s;
    for (size_t r = 0; r < runs.size(); ++r) {
      const auto& run = runs[(first_s + r) % runs.size()];
      if (run.type == SectionType::S) {
        s_runs.push_back(run);
        chains.emplace_back();  // the chain after this S run (may stay empty)
        continue;
      }
      for (size_t k = run.first;; k = (k + 1) % n_) {
        chains.back().seq.push_back(k);
        if (k == run.last) break;
      }
    }
    // chains[i] lies between s_runs[i] and s_runs[i + 1].
    for (Chain& c : chains) {
      for (size_t p = 0; p < c.seq.size(); ++p)
        if (smp_[c.seq[p]].on_closure) {
          if (!c.reachable) c.ja = p;
          c.jb = p;
          c.reachable = true;
        }
      if (!c.reachable || c.seq.empty()) continue;
      // Tails may start before their junction, up to 2*Rmin into the middle (never across a
      // C sample), so branches can leave from there: a cusp is reached from far out. They
      // are trimmed back to the first pose a branch uses once the branches are known.
      const size_t reach_samples = static_cast<size_t>(std::ceil(2.0 * cfg_.rmin / std::max(h_, 1e-9)));
      size_t ext = std::min(reach_samples, (c.jb - c.ja) / 2);
      auto clear_of_c = [&](size_t from, size_t to) {
        for (size_t p = from; p <= to; ++p)
          if (smp_[c.seq[p]].type == SectionType::C) return false;
        return true;
      };
      size_t ea = 0, eb = 0;
      while (ea < ext && clear_of_c(c.ja, c.ja + ea + 1)) ++ea;
      while (eb < ext && clear_of_c(c.jb - eb - 1, c.jb)) ++eb;
      for (size_t p = c.ja + ea + 1; p-- > 0;) c.tail_a.samples.push_back(c.seq[p]);
      c.tail_a.dir = -1;
      c.tail_a.junction = ea;
      for (size_t p = c.jb - eb; p < c.seq.size(); ++p) c.tail_b.samples.push_back(c.seq[p]);
      c.tail_b.dir = 1;
      c.tail_b.junction = eb;
    }
    const size_t m = chains.size();
    for (size_t i = 0; i < m; ++i) {
      Chain& before = chains[(i + m - 1) % m];
      Chain& after = chains[i];
      plan_branches(s_runs[i], before.reachable ? &before.tail_b : nullptr,
                    after.reachable ? &after.tail_a : nullptr);
    }
    // Trim each tail to its junction or to the first pose a branch leaves from, and shorten
    // the middle to meet it.
    for (Chain& c : chains) {
      if (!c.reachable) continue;
      for (Tail* t : {&c.tail_a, &c.tail_b}) {
        size_t keep = t->junction;
        if (!t->branches.empty()) keep = std::min(keep, t->branches.begin()->first);
        if (keep == 0) continue;
        t->samples.erase(t->samples.begin(), t->samples.begin() + static_cast<std::ptrdiff_t>(keep));
        std::map<size_t, std::vector<Branch>> moved;
        for (auto& [pos, list] : t->branches) moved[pos - keep] = std::move(list);
        t->branches = std::move(moved);
        t->junction -= keep;
      }
      c.ja += c.tail_a.junction;
      c.jb -= c.tail_b.junction;
      c.tail_a.junction = c.tail_b.junction = 0;
    }

    // Order: greedy over chains; each chain either runs its middle forwards (then tail b,
    // then tail a) or backwards (tail a, then tail b), whichever starts nearer.
    std::vector<bool> done(m, false);
    bool started = false;
    for (size_t count = 0; count < m; ++count) {
      size_t best = m;
      int best_dir = 1;
      double best_d = INFINITY;
      for (size_t i = 0; i < m; ++i) {
        if (done[i] || !chains[i].reachable) continue;
        for (int dir : {1, -1}) {
          const Pose s = dir > 0 ? pose_of(chains[i].seq[chains[i].ja], 1)
                                 : pose_of(chains[i].seq[chains[i].jb], -1);
          const double d = started ? connect_lower_bound(path_.pose(), s) : 0.0;
          if (d < best_d) { best_d = d; best = i; best_dir = dir; }
        }
      }
      if (best == m) break;
      done[best] = true;
      Chain& c = chains[best];
      const Pose s = best_dir > 0 ? pose_of(c.seq[c.ja], 1) : pose_of(c.seq[c.jb], -1);
      if (!started) {
        if (!reach(s)) return LoopOutcome::NoEntry;
        started = true;
      } else if ((to_section_hint_ = in_.sample_section[best_dir > 0 ? c.seq[c.ja] : c.seq[c.jb]]),
                 !link_backing_up(s, MoveKind::Link, -1, last_section_, true, path_.kerf_stack())) {
        continue;
      }
      std::vector<size_t> middle(c.seq.begin() + static_cast<std::ptrdiff_t>(c.ja),
                                 c.seq.begin() + static_cast<std::ptrdiff_t>(c.jb) + 1);
      if (best_dir < 0) std::reverse(middle.begin(), middle.end());
      const size_t reached = follow(middle, best_dir);
      if (reached < middle.size()) continue;
      const Tail& first = best_dir > 0 ? c.tail_b : c.tail_a;
      const Tail& second = best_dir > 0 ? c.tail_a : c.tail_b;
      run_tail(first);
      if (!second.samples.empty()) {
        const Pose s2 = pose_of(second.samples.front(), second.dir);
        const int sec2 = in_.sample_section[second.samples.front()];
        const int sec1 = first.samples.empty() ? -1 : in_.sample_section[first.samples.back()];
        to_section_hint_ = sec2;
        if (link_backing_up(s2, MoveKind::Link, -1, sec1, true, path_.kerf_stack())) {
          mark(sec2, second.dir);
          run_tail(second);
        }
      }
    }
    return started ? LoopOutcome::Planned : LoopOutcome::NoEntry;
  }

  // No S section: one pass round the loop from an on-closure sample back to it.
  LoopOutcome cyclic(const std::function<bool(const Pose&)>& reach) {
    size_t k0 = n_;
    for (size_t k = 0; k < n_ && k0 == n_; ++k)
      if (smp_[k].type == SectionType::O && smp_[(k + n_ - 1) % n_].type != SectionType::O) k0 = k;
    for (size_t k = 0; k < n_ && k0 == n_; ++k)
      if (smp_[k].type == SectionType::O) k0 = k;
    for (size_t k = 0; k < n_ && k0 == n_; ++k)
      if (smp_[k].on_closure) k0 = k;
    if (!reach(pose_of(k0, 1))) return LoopOutcome::NoEntry;
    std::vector<size_t> seq;
    for (size_t i = 0; i <= n_; ++i) seq.push_back((k0 + i) % n_);
    mark(in_.sample_section[k0], 1);
    follow(seq, 1);
    return LoopOutcome::Planned;
  }

 private:
  const LoopInput& in_;
  const std::vector<Sample>& smp_;
  const PlannerConfig& cfg_;
  const WasteMap& waste_;
  const ConnectContext& ctx_;
  PathBuilder& path_;
  const LoopBookkeeping& book_;
  size_t n_;
  double h_;
  // Least distance along the curve between S branch targets: the saw-tooth pitch. Between
  // branches the curve stays uncut unless a branch runs close along it.
  double branch_pitch_;
  int last_section_ = -1;
  int to_section_hint_ = -1;
};

}  // namespace

LoopOutcome LoopPlanner::plan(const LoopInput& in, PathBuilder& path, const LoopBookkeeping& book,
                              const std::function<bool(const Pose&)>& reach) const {
  Solver solver(in, cfg_, waste_, ctx_, path, book);
  return solver.run(reach);
}

}  // namespace kerf::planner
