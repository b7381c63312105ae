#include "timing/timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "timing/huge_pages.hpp"

namespace kerf::timing {
namespace {

using formats::TrajectoryRow;
using geometry::Pose;
constexpr double kPi = std::numbers::pi;
// Vertices closer than this are one vertex (the planner repeats joining points).
constexpr double kSameVertex = 1e-6;  // mm
// Grid rows this near a vertex or stop row are left out: they would say nothing new.
constexpr double kSameTime = 1e-9;  // s

double unwrap_near(double theta, double ref) { return ref + std::remainder(theta - ref, 2 * kPi); }

// The time law's vectors and the rows run to tens of MB at 10^5 vertices (gear: 512 k rows,
// 33 MB) and are written once, front to back: asked for huge pages, a reserved block faults in
// a few hundred times instead of ~8 k per 33 MB. Gear at 10^5, --formats json: 25.8 k -> ~12 k
// minor faults (docs/performance.md).
template <class T>
void advise_huge_pages(const std::vector<T>& v) {
  timing::advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// One straight piece of the path between consecutive distinct vertices.
struct Seg {
  Pose a, b;  // headings unwrapped along the whole path
  double len = 0.0;
  double kappa = 0.0;  // curvature of the motion, forward sense (1/mm)
  double phi = 0.0;    // blade angle for kappa
  int dir = 1, cut = 0, section = -1;
  char kind = 'L';
};

// Half a segment: the time law's unit, with one speed limit and a linear blade angle.
struct Piece {
  int seg = 0;
  bool second = false;  // the half from the midpoint to the end
  double len = 0.0;
  double phi0 = 0.0, phi1 = 0.0;  // blade angle at its start and end
  double vlim = 0.0;
  // Speeds at the ends and the profile inside: accelerate to vpeak, cruise, decelerate.
  double v0 = 0.0, v1 = 0.0, vpeak = 0.0;
  double t_acc = 0.0, t_cruise = 0.0, t_dec = 0.0, s_acc = 0.0;
  double time() const { return t_acc + t_cruise + t_dec; }
  // Distance from the start and speed at time tau after the start.
  void at(double tau, double a, double& s, double& v) const {
    tau = std::clamp(tau, 0.0, time());
    if (tau <= t_acc) {
      s = v0 * tau + 0.5 * a * tau * tau;
      v = v0 + a * tau;
    } else if (tau <= t_acc + t_cruise) {
      s = s_acc + vpeak * (tau - t_acc);
      v = vpeak;
    } else {
      const double u = tau - t_acc - t_cruise;
      s = s_acc + vpeak * t_cruise + vpeak * u - 0.5 * a * u * u;
      v = vpeak - a * u;
    }
    s = std::clamp(s, 0.0, len);
    v = std::max(v, 0.0);
  }
};

// A vertex between segments (or a path end), where the blade may stop.
struct Node {
  bool stop = false;
  double dwell = 0.0;  // s, spent stopped here
  double steer = 0.0;  // s of the dwell spent steering (at its start)
  double arrive = 0.0, depart = 0.0;
};

void validate(const TimingConfig& c) {
  auto pos = [](double v) { return std::isfinite(v) && v > 0; };
  auto nonneg = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!pos(c.feed)) throw std::invalid_argument("timing: feed must be positive");
  if (!pos(c.accel)) throw std::invalid_argument("timing: accel must be positive");
  if (!pos(c.dt)) throw std::invalid_argument("timing: dt must be positive");
  if (!nonneg(c.wheel_base)) throw std::invalid_argument("timing: wheel_base must be >= 0");
  if (!pos(c.wheel_max)) throw std::invalid_argument("timing: wheel_max must be positive");
  if (!pos(c.blade_depth)) throw std::invalid_argument("timing: blade_depth must be positive");
  if (!nonneg(c.steer_rate)) throw std::invalid_argument("timing: steer_rate must be >= 0");
  if (!nonneg(c.cut_change_time)) throw std::invalid_argument("timing: cut_change_time must be >= 0");
  if (!nonneg(c.kappa_jump)) throw std::invalid_argument("timing: kappa_jump must be >= 0");
  const auto& d = c.reversal_dwell;
  if (!nonneg(d.slow_below) || !nonneg(d.slow) || !std::isfinite(d.intercept) || !std::isfinite(d.slope))
    throw std::invalid_argument("timing: reversal dwell law must be finite, speeds and times >= 0");
}

class TimeLaw {
 public:
  TimeLaw(const planner::Plan& plan, const TimingConfig& cfg) : cfg_(cfg) {
    kappa_jump_ = cfg.kappa_jump > 0 ? cfg.kappa_jump : 0.05 / plan.config.rmin;
    flatten(plan);
    if (segs_.empty()) return;
    mark_stops();
    build_pieces();
    plan_speeds();
  }

  std::vector<TrajectoryRow> rows() const;

 private:
  double phi_of(double kappa) const { return std::atan(cfg_.blade_depth * kappa); }
  double kappa_of(double phi) const { return std::tan(phi) / cfg_.blade_depth; }
  // Wheel speed factors (left, right) per unit of signed speed.
  std::pair<double, double> wheels(double kappa) const {
    const double h = 0.5 * kappa * cfg_.wheel_base;
    return {1.0 - h, 1.0 + h};
  }
  double wheel_limit(double kappa_abs) const {
    return cfg_.wheel_base > 0 ? cfg_.wheel_max / (1.0 + 0.5 * kappa_abs * cfg_.wheel_base) : cfg_.feed;
  }

  void flatten(const planner::Plan& plan) {
    size_t points = 0;
    for (const planner::PathRun& run : plan.path) points += run.points.size();
    segs_.reserve(points);  // at most one segment a point
    advise_huge_pages(segs_);
    bool have = false;
    planner::PathPoint cur;  // the last vertex kept, heading unwrapped
    for (const planner::PathRun& run : plan.path) {
      if (run.points.empty()) continue;
      const planner::PathPoint& first = run.points.front();
      if (!have || geometry::distance(first.pose.p, cur.pose.p) > kSameVertex || segs_.empty() ||
          segs_.back().cut != run.cut) {
        // A new cut (or the first): the blade goes in here, turned the nearest way.
        const double theta = have ? unwrap_near(first.pose.theta, cur.pose.theta) : first.pose.theta;
        cur = first;
        cur.pose.theta = theta;
        have = true;
      }
      for (size_t i = 1; i < run.points.size(); ++i) {
        const planner::PathPoint& p1 = run.points[i];
        const double len = geometry::distance(cur.pose.p, p1.pose.p);
        if (len < kSameVertex) continue;
        Seg s;
        s.a = cur.pose;
        s.b = p1.pose;
        s.b.theta = unwrap_near(p1.pose.theta, cur.pose.theta);
        s.len = len;
        s.kappa = p1.kappa;  // a point's kappa belongs to the motion arriving at it
        s.phi = phi_of(s.kappa);
        s.dir = run.direction < 0 ? -1 : 1;
        s.cut = run.cut;
        s.section = run.section;
        s.kind = planner::to_char(run.kind);
        segs_.push_back(s);
        cur = p1;
        cur.pose.theta = s.b.theta;
      }
    }
  }

  // Node j sits before segment j (node n after the last one).
  void mark_stops() {
    const size_t n = segs_.size();
    nodes_.assign(n + 1, Node{});
    nodes_.front().stop = nodes_.back().stop = true;
    for (size_t j = 1; j < n; ++j) {
      const Seg &p = segs_[j - 1], &q = segs_[j];
      Node& nd = nodes_[j];
      const bool moved = geometry::distance(p.b.p, q.a.p) > kSameVertex;
      const bool new_cut = p.cut != q.cut || moved;
      const bool reverse = p.dir != q.dir;
      const bool jump = std::abs(q.kappa - p.kappa) > kappa_jump_;
      bool wheel_flip = false;
      if (cfg_.wheel_base > 0) {
        const auto [lp, rp] = wheels(p.kappa);
        const auto [lq, rq] = wheels(q.kappa);
        wheel_flip = lp * lq < 0 || rp * rq < 0;
      }
      nd.stop = new_cut || reverse || jump || wheel_flip;
      if (new_cut) nd.dwell = cfg_.cut_change_time;
    }
  }

  void build_pieces() {
    const size_t n = segs_.size();
    // Blade angle at each node: continuous across smooth nodes, where it is interpolated so
    // that it changes linearly from one segment's midpoint to the next one's.
    std::vector<double> phi_in(n + 1), phi_out(n + 1);
    for (size_t j = 0; j <= n; ++j) {
      const double before = j > 0 ? segs_[j - 1].phi : segs_[j].phi;
      const double after = j < n ? segs_[j].phi : segs_[j - 1].phi;
      if (nodes_[j].stop) {
        phi_in[j] = before;
        phi_out[j] = after;
      } else {
        const double la = segs_[j - 1].len, lb = segs_[j].len;
        phi_in[j] = phi_out[j] = before + (after - before) * la / (la + lb);
      }
    }
    pieces_.clear();
    pieces_.reserve(2 * n);
    advise_huge_pages(pieces_);
    for (size_t j = 0; j < n; ++j) {
      const Seg& s = segs_[j];
      for (int h = 0; h < 2; ++h) {
        Piece pc;
        pc.seg = static_cast<int>(j);
        pc.second = h == 1;
        pc.len = 0.5 * s.len;
        pc.phi0 = h == 0 ? phi_out[j] : s.phi;
        pc.phi1 = h == 0 ? s.phi : phi_in[j + 1];
        const double kmax = std::max(std::abs(kappa_of(pc.phi0)), std::abs(kappa_of(pc.phi1)));
        pc.vlim = std::min(cfg_.feed, wheel_limit(kmax));
        const double dphi = std::abs(pc.phi1 - pc.phi0);
        if (cfg_.steer_rate > 0 && dphi > 0) pc.vlim = std::min(pc.vlim, cfg_.steer_rate * pc.len / dphi);
        pieces_.push_back(pc);
      }
    }
    // Dwells at stops: steering through the blade angle jump, then a pause for every wheel
    // that reverses, with the wheel's speed at the limit of the piece that follows.
    for (size_t j = 1; j < n; ++j) {
      Node& nd = nodes_[j];
      if (!nd.stop || segs_[j - 1].cut != segs_[j].cut) continue;
      const Seg &p = segs_[j - 1], &q = segs_[j];
      nd.steer = cfg_.steer_rate > 0 ? std::abs(phi_out[j] - phi_in[j]) / cfg_.steer_rate : 0.0;
      const double v_after = q.dir * pieces_[2 * j].vlim;
      double pause = 0.0;
      if (cfg_.wheel_base > 0) {
        const auto [lp, rp] = wheels(p.kappa);
        const auto [lq, rq] = wheels(q.kappa);
        if (p.dir * lp * lq * q.dir < 0) pause = std::max(pause, cfg_.reversal_dwell.at(v_after * lq));
        if (p.dir * rp * rq * q.dir < 0) pause = std::max(pause, cfg_.reversal_dwell.at(v_after * rq));
      } else if (p.dir != q.dir) {
        pause = cfg_.reversal_dwell.at(v_after);
      }
      nd.dwell = nd.steer + pause;
    }
  }

  // Forward-backward pass over the pieces' end speeds, then each piece's profile.
  void plan_speeds() {
    const size_t m = pieces_.size();
    const double a = cfg_.accel;
    std::vector<double> v(m + 1, 0.0), cap(m + 1, 0.0);
    for (size_t k = 1; k < m; ++k) {
      const bool vertex = k % 2 == 0;
      cap[k] = vertex && nodes_[k / 2].stop ? 0.0 : std::min(pieces_[k - 1].vlim, pieces_[k].vlim);
    }
    for (size_t k = 0; k < m; ++k) v[k + 1] = std::min(cap[k + 1], std::sqrt(v[k] * v[k] + 2 * a * pieces_[k].len));
    for (size_t k = m; k-- > 0;) v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] + 2 * a * pieces_[k].len));
    double t = 0.0;
    for (size_t k = 0; k < m; ++k) {
      Piece& pc = pieces_[k];
      if (k % 2 == 0) {
        Node& nd = nodes_[k / 2];
        nd.arrive = t;
        t += nd.dwell;
        nd.depart = t;
      }
      pc.v0 = v[k];
      pc.v1 = v[k + 1];
      pc.vpeak = std::min(pc.vlim, std::sqrt(0.5 * (pc.v0 * pc.v0 + pc.v1 * pc.v1) + a * pc.len));
      pc.vpeak = std::max({pc.vpeak, pc.v0, pc.v1});
      pc.s_acc = (pc.vpeak * pc.vpeak - pc.v0 * pc.v0) / (2 * a);
      const double s_dec = (pc.vpeak * pc.vpeak - pc.v1 * pc.v1) / (2 * a);
      const double s_cruise = std::max(0.0, pc.len - pc.s_acc - s_dec);
      pc.t_acc = (pc.vpeak - pc.v0) / a;
      pc.t_dec = (pc.vpeak - pc.v1) / a;
      pc.t_cruise = pc.vpeak > 0 ? s_cruise / pc.vpeak : 0.0;
      t += pc.time();
    }
    nodes_.back().arrive = nodes_.back().depart = t;
  }

  TrajectoryRow row_at(const Piece& pc, double t, double tau) const {
    const Seg& s = segs_[pc.seg];
    double ds = 0.0, v = 0.0;
    pc.at(tau, cfg_.accel, ds, v);
    const double u = std::clamp(((pc.second ? pc.len : 0.0) + ds) / s.len, 0.0, 1.0);
    const double phi = pc.phi0 + (pc.phi1 - pc.phi0) * (pc.len > 0 ? ds / pc.len : 0.0);
    const geometry::Point p = s.a.p + u * (s.b.p - s.a.p);
    return {t, p.x, p.y, s.a.theta + u * (s.b.theta - s.a.theta), s.dir * v, kappa_of(phi), s.dir, s.cut, s.section,
            s.kind};
  }

  TimingConfig cfg_;
  double kappa_jump_ = 0.0;
  std::vector<Seg> segs_;
  std::vector<Node> nodes_;
  std::vector<Piece> pieces_;
};

std::vector<TrajectoryRow> TimeLaw::rows() const {
  std::vector<TrajectoryRow> out;
  if (segs_.empty()) return out;
  const double dt = cfg_.dt;
  const size_t n = segs_.size();
  // At most one grid row per dt of the whole time plus one per grid stretch (three a node),
  // and two rows a node: reserved at once, the rows are written where they stay (at 10^5
  // vertices, 37 MB that growing by doubling would copy and fault in twice over). Pages
  // reserved beyond the last row are never touched, so they cost no memory.
  out.reserve(static_cast<size_t>(nodes_.back().depart / dt) + 5 * (n + 1) + 1);
  advise_huge_pages(out);
  // Grid rows at multiples of dt in (t0, t1), leaving out those within kSameTime of an end
  // that has a row of its own.
  auto grid = [&](double t0, double t1, bool row_at_t0, bool row_at_t1, auto&& make) {
    for (double k = std::floor(t0 / dt);; ++k) {
      const double t = k * dt;
      if (t > t1 || (row_at_t1 && t >= t1 - kSameTime)) break;
      if (t <= t0 || (row_at_t0 && t <= t0 + kSameTime)) continue;
      out.push_back(make(t));
    }
  };
  for (size_t j = 0; j <= n; ++j) {
    const Node& nd = nodes_[j];
    const Seg* before = j > 0 ? &segs_[j - 1] : nullptr;
    const Seg* after = j < n ? &segs_[j] : nullptr;
    if (nd.stop) {
      const double phi_b = before ? pieces_[2 * j - 1].phi1 : pieces_[0].phi0;
      const double phi_a = after ? pieces_[2 * j].phi0 : phi_b;
      if (before)
        out.push_back({nd.arrive, before->b.p.x, before->b.p.y, before->b.theta, 0.0, kappa_of(phi_b), 0, before->cut,
                       before->section, before->kind});
      if (before && after && before->cut == after->cut) {
        // Stopped: steer from phi_b to phi_a, then wait for the wheels.
        grid(nd.arrive, nd.depart, true, true, [&](double t) {
          const double w = nd.steer > 0 ? std::clamp((t - nd.arrive) / nd.steer, 0.0, 1.0) : 1.0;
          return TrajectoryRow{t, after->a.p.x, after->a.p.y, after->a.theta, 0.0,
                               kappa_of(phi_b + w * (phi_a - phi_b)), 0, after->cut, after->section, after->kind};
        });
      }
      if (after)
        out.push_back({nd.depart, after->a.p.x, after->a.p.y, after->a.theta, 0.0, kappa_of(phi_a), 0, after->cut,
                       after->section, after->kind});
    } else {
      const Piece& pin = pieces_[2 * j - 1];
      TrajectoryRow r = row_at(pin, nd.arrive, pin.time());
      r.x = before->b.p.x;
      r.y = before->b.p.y;
      r.theta = before->b.theta;
      out.push_back(r);
      if (after->kind != before->kind || after->section != before->section || after->dir != before->dir) {
        r.kind = after->kind;
        r.section = after->section;
        r.dir = after->dir;
        out.push_back(r);
      }
    }
    if (!after) break;
    // The two halves of segment j, and the midpoint between them (no row needed there).
    const Piece& h0 = pieces_[2 * j];
    const Piece& h1 = pieces_[2 * j + 1];
    const double t_mid = nd.depart + h0.time();
    const double t_end = t_mid + h1.time();
    grid(nd.depart, t_mid, true, false, [&](double t) { return row_at(h0, t, t - nd.depart); });
    grid(t_mid, t_end, false, true, [&](double t) { return row_at(h1, t, t - t_mid); });
  }
  return out;
}

}  // namespace

TimingConfig timing_config(const formats::ToolProfile& tool, const formats::RobotProfile& robot) {
  TimingConfig c;
  c.feed = tool.feed;
  c.blade_depth = tool.blade_depth;
  c.accel = robot.accel;
  c.wheel_base = robot.wheel_base;
  c.wheel_max = robot.wheel_max;
  c.steer_rate = robot.steer_rate;
  c.reversal_dwell = robot.reversal_dwell;
  c.cut_change_time = robot.cut_change_time;
  return c;
}

formats::Trajectory time_plan(const planner::Plan& plan, const TimingConfig& cfg, formats::TrajectoryMeta meta) {
  validate(cfg);
  formats::Trajectory traj;
  meta.rmin = plan.config.rmin;
  meta.feed = cfg.feed;
  meta.dt = cfg.dt;
  meta.kerf = plan.config.kerf;
  meta.accel = cfg.accel;
  if (cfg.wheel_base > 0) {
    meta.wheel_base = cfg.wheel_base;
    meta.wheel_max = cfg.wheel_max;
  }
  nlohmann::json extra = meta.extra_json.empty() ? nlohmann::json::object() : nlohmann::json::parse(meta.extra_json);
  const double kappa_jump = cfg.kappa_jump > 0 ? cfg.kappa_jump : 0.05 / plan.config.rmin;
  extra["time_law"] = {
      {"blade_depth", cfg.blade_depth},
      {"steer_rate", cfg.steer_rate},
      {"kappa_jump", kappa_jump},
      {"cut_change_time", cfg.cut_change_time},
      {"reversal_dwell",
       {{"slow_below", cfg.reversal_dwell.slow_below},
        {"slow", cfg.reversal_dwell.slow},
        {"intercept", cfg.reversal_dwell.intercept},
        {"slope", cfg.reversal_dwell.slope}}}};
  meta.extra_json = extra.dump();
  traj.meta = std::move(meta);
  traj.rows = TimeLaw(plan, cfg).rows();
  return traj;
}

double duration(const formats::Trajectory& traj) {
  return traj.rows.empty() ? 0.0 : traj.rows.back().t - traj.rows.front().t;
}

}  // namespace kerf::timing
