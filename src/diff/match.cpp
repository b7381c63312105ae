// Windowed nearest-point matching of logged poses to the planned path (match.hpp).
#include "diff/match.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kerf::diff {
namespace {

// The window ahead covers what the robot can gain on its match in one logged period: its own
// move (a fast catch-up, a gap in the log), and where it is far off the path, how far the
// nearest point can slide along a bend (about the distance from the path).
constexpr double kAheadMm = 25.0;        // a few plan rows even for a robot standing still
constexpr double kAheadPerMove = 3.0;    // progress can outrun the robot's move on a bend
constexpr double kAheadPerError = 2.0;   // the nearest point slides along a bend by ~ the error
// Behind: a robot that overshoots a stop and comes back, or noise around a slow stretch;
// small, so a reverse move along the kerf just cut is not matched to the forward pass.
constexpr double kBehindMm = 10.0;
// Where passes of the plan lie on each other (a reverse move on its own kerf, the teeth of a
// saw-tooth section, a stop) the place does not tell them apart, but the time does: a
// candidate pays this many mm per s its plan time is away from the one the run's lag
// predicts (below). Saw-tooth passes over one spot are seconds apart, so 1 mm/s outweighs
// pose noise (about 1 mm), while passes far apart in place are told apart by place alone.
constexpr double kTimeWeight = 1.0;
// The expected plan time follows the run's lag through a low-pass filter of this time
// constant: a robot that really falls behind is followed within seconds, while a match stuck
// on the approach to a planned stop (the robot stopped 0.5 mm short of it) falls behind the
// expected time and so gives way to the stop itself.
constexpr double kLagFilterS = 2.0;
// The first row goes to the earliest pass of the plan within this of the nearest: pose noise.
constexpr double kFirstTieMm = 1.0;
// Lag is measured from the clocks' offset over this long after the robot leaves the start:
// 20 rows at kerf-run's 20 Hz, enough for a median to shrug off pose noise, short enough
// that a run that falls behind early is still seen to.
constexpr double kLagReferenceS = 1.0;
// Rows at one place: consecutive rows closer than this are a planned stop.
constexpr double kStillMm = 1e-6;

struct Candidate {
  size_t seg = 0;   // the segment, moved to the stop's own segment at a planned stop
  double u = 0.0;
  double t = 0.0;   // plan time at the match
  double qx = 0.0, qy = 0.0;
  double dist = 0.0;
  double progress = 0.0;
  double score = std::numeric_limits<double>::infinity();
};

double interpolate(double a, double b, double u) { return a + u * (b - a); }

Candidate project(const PlanPath& plan, size_t seg, double x, double y) {
  const auto& a = plan.row(seg);
  const auto& b = plan.row(seg + 1);
  const double abx = b.x - a.x, aby = b.y - a.y;
  const double l2 = abx * abx + aby * aby;
  double u = l2 > 0.0 ? ((x - a.x) * abx + (y - a.y) * aby) / l2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  Candidate c;
  c.seg = seg;
  c.u = u;
  c.qx = a.x + u * abx;
  c.qy = a.y + u * aby;
  const double dx = x - c.qx, dy = y - c.qy;
  c.dist = std::sqrt(dx * dx + dy * dy);  // not hypot: this is the inner loop, and no overflow is possible
  c.progress = interpolate(plan.travel(seg), plan.travel(seg + 1), u);
  return c;
}

class Matcher {
 public:
  Matcher(const PlanPath& plan, const MatchOptions& o) : plan_(plan), o_(o) {}

  std::vector<Match> run(const Log& log) {
    if (log.rows.size() >= std::numeric_limits<uint32_t>::max() || plan_.segments() >= std::numeric_limits<uint32_t>::max())
      throw std::length_error("kerf diff matches logs and plans of fewer than 2^32 rows");
    std::vector<Match> out;
    out.reserve(log.rows.size());
    for (size_t i = 0; i < log.rows.size(); ++i) {
      const LogRow& r = log.rows[i];
      if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.theta)) continue;
      out.push_back(match_row(i, r));
    }
    relative_lag(log, out);
    return out;
  }

 private:
  Candidate search(double x, double y, double t_log) const {
    if (!locked_) return first_match(x, y);
    const double move = std::hypot(x - last_x_, y - last_y_);
    const double ahead = o_.ahead_mm + o_.ahead_per_move * move + o_.ahead_per_error * std::abs(last_error_);
    const double expected = departed_ ? t_log - offset_filter_ : start_t_;
    size_t lo = cursor_seg_, hi = cursor_seg_;
    while (lo > 0 && plan_.travel(lo) > cursor_ - o_.behind_mm) --lo;
    while (hi + 1 < plan_.segments() && plan_.travel(hi + 1) <= cursor_ + ahead) ++hi;
    Candidate best;
    for (size_t s = lo; s <= hi; ++s) {
      // The rows of a stop are one candidate: take its first segment, skip the rest.
      if (s > lo && plan_.travel(s + 1) - plan_.travel(s) <= kStillMm && plan_.still_from(s) < s) continue;
      Candidate c = project(plan_, s, x, y);
      timed(c, expected);
      c.score = c.dist + o_.time_weight * std::abs(c.t - expected);
      if (c.score < best.score) best = c;
    }
    return best;
  }

  // The first row: the nearest place on the whole plan (a resumed run starts anywhere), the
  // earliest of those about as near (a closed path starts where it ends).
  Candidate first_match(double x, double y) const {
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t s = 0; s < plan_.segments(); ++s) nearest = std::min(nearest, project(plan_, s, x, y).dist);
    for (size_t s = 0; s < plan_.segments(); ++s) {
      Candidate c = project(plan_, s, x, y);
      if (c.dist > nearest + kFirstTieMm) continue;
      // The first pass this near: follow it down to its own nearest point.
      while (s + 1 < plan_.segments()) {
        const Candidate next = project(plan_, s + 1, x, y);
        if (next.dist > c.dist) break;
        c = next;
        ++s;
      }
      timed(c, -std::numeric_limits<double>::infinity());  // a stop's first row
      return c;
    }
    Candidate c = project(plan_, 0, x, y);
    timed(c, -std::numeric_limits<double>::infinity());
    return c;
  }

  // The plan's time at a candidate. At a row of a planned stop the place does not say when,
  // so the stop's time is the expected one, clamped to the stop, and the candidate moves to
  // the stop's segment that holds that time (for its kind and direction).
  void timed(Candidate& c, double expected) const {
    const bool at_row = c.u <= 0.0 || c.u >= 1.0;
    if (!at_row) {
      c.t = interpolate(plan_.row(c.seg).t, plan_.row(c.seg + 1).t, c.u);
      return;
    }
    const size_t k = c.u <= 0.0 ? c.seg : c.seg + 1;
    const size_t a = plan_.still_from(k), b = plan_.still_to(k);
    c.t = std::clamp(expected, plan_.row(a).t, plan_.row(b).t);
    if (a == b) return;
    // The last row of the stop at or before t (binary: a program stop may be minutes long).
    size_t lo = a, hi = b;
    while (hi - lo > 1) {
      const size_t mid = lo + (hi - lo) / 2;
      (plan_.row(mid).t <= c.t ? lo : hi) = mid;
    }
    c.seg = std::min(lo, plan_.segments() - 1);
    c.u = 0.0;  // every row of the stop is at the same place
  }

  Match match_row(size_t i, const LogRow& r) {
    const Candidate c = search(r.x, r.y, r.t);
    Match m;
    m.u = c.u;
    m.plan_t = c.t;
    m.log_row = static_cast<uint32_t>(i);
    m.segment = static_cast<uint32_t>(c.seg);
    m.progress = c.progress;
    const double theta = interpolate(plan_.row(c.seg).theta, plan_.row(c.seg + 1).theta, c.u);
    const double nx = -std::sin(theta), ny = std::cos(theta);
    m.cross_track = ((r.x - c.qx) * nx + (r.y - c.qy) * ny) >= 0.0 ? c.dist : -c.dist;
    m.heading = wrap_angle(r.theta - theta);
    departed_ = departed_ || c.progress > kDepartMm;
    arrived_ = arrived_ || c.progress >= plan_.length() - kDepartMm;
    m.lag = r.t - m.plan_t;  // the clocks' offset for now; made relative in relative_lag()
    m.timed = departed_ && !arrived_before_;
    arrived_before_ = arrived_;
    if (!locked_ || !departed_) {
      start_t_ = locked_ ? start_t_ : m.plan_t;
      offset_filter_ = m.lag;
    } else {
      const double a = std::min(1.0, std::max(0.0, r.t - last_t_) / kLagFilterS);
      offset_filter_ += a * (m.lag - offset_filter_);
    }
    last_t_ = r.t;
    locked_ = true;
    if (c.progress > cursor_) {
      cursor_ = c.progress;
      cursor_seg_ = c.seg;
    }
    last_x_ = r.x;
    last_y_ = r.y;
    last_error_ = c.dist;
    return m;
  }

  // The two clocks start at different times: lag is the offset between them less its value
  // when the robot left the start, the median over kLagReferenceS so one noisy pose does not
  // shift the whole run.
  static void relative_lag(const Log& log, std::vector<Match>& matches) {
    std::vector<double> reference;
    double t0 = 0.0;
    for (const Match& m : matches) {
      if (!m.timed) continue;
      const double t = log.rows[m.log_row].t;
      if (reference.empty()) t0 = t;
      if (t > t0 + kLagReferenceS) break;
      reference.push_back(m.lag);
    }
    double offset = 0.0;
    if (!reference.empty()) {
      const auto mid = reference.begin() + static_cast<std::ptrdiff_t>(reference.size() / 2);
      std::nth_element(reference.begin(), mid, reference.end());
      offset = *mid;
    }
    for (Match& m : matches) m.lag = m.timed ? m.lag - offset : 0.0;
  }

  const PlanPath& plan_;
  const MatchOptions& o_;
  bool locked_ = false, departed_ = false, arrived_ = false, arrived_before_ = false;
  double cursor_ = 0.0;
  size_t cursor_seg_ = 0;
  double offset_filter_ = 0.0;  // the clocks' offset, low-passed: log t minus plan t expected
  double start_t_ = 0.0, last_t_ = 0.0;
  double last_x_ = 0.0, last_y_ = 0.0, last_error_ = 0.0;
};

// A segment's attributes: the motion between two rows is that of the row that moves
// (a row at a change of dir or kind carries the new stretch's values).
int segment_dir(const formats::TrajectoryRow& a, const formats::TrajectoryRow& b) {
  if (std::hypot(b.x - a.x, b.y - a.y) <= kStillMm) return 0;
  return a.dir != 0 ? a.dir : b.dir;
}

}  // namespace

MatchOptions::MatchOptions()
    : ahead_mm(kAheadMm),
      ahead_per_move(kAheadPerMove),
      ahead_per_error(kAheadPerError),
      behind_mm(kBehindMm),
      time_weight(kTimeWeight) {}

PlanPath::PlanPath(const formats::Trajectory& trajectory, const std::string& path) : rows_(trajectory.rows) {
  if (rows_.size() < 2)
    throw formats::InputError(path, "", "the plan has " + std::to_string(rows_.size()) + " rows; a path needs 2 or more");
  const size_t n = rows_.size();
  travel_.assign(n, 0.0);
  for (size_t i = 1; i < n; ++i)
    travel_[i] = travel_[i - 1] + std::hypot(rows_[i].x - rows_[i - 1].x, rows_[i].y - rows_[i - 1].y);
  seg_dir_.resize(n - 1);
  seg_kind_.resize(n - 1);
  seg_section_.resize(n - 1);
  for (size_t s = 0; s + 1 < n; ++s) {
    const auto& a = rows_[s];
    const auto& b = rows_[s + 1];
    seg_dir_[s] = segment_dir(a, b);
    const auto& mover = (a.dir != 0 || b.dir == 0) ? a : b;
    seg_kind_[s] = mover.kind;
    seg_section_[s] = mover.section;
  }
  still_from_.resize(n);
  still_to_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const bool same = i > 0 && travel_[i] - travel_[i - 1] <= kStillMm;
    still_from_[i] = same ? still_from_[i - 1] : i;
  }
  for (size_t i = n; i-- > 0;) {
    const bool same = i + 1 < n && travel_[i + 1] - travel_[i] <= kStillMm;
    still_to_[i] = same ? still_to_[i + 1] : i;
  }
}

std::vector<Match> match_log(const PlanPath& plan, const Log& log, const MatchOptions& options) {
  return Matcher(plan, options).run(log);
}

double wrap_angle(double a) {
  constexpr double kTwoPi = 2.0 * M_PI;
  double w = std::fmod(a, kTwoPi);
  if (w > M_PI) w -= kTwoPi;
  if (w <= -M_PI) w += kTwoPi;
  return w;
}

}  // namespace kerf::diff
