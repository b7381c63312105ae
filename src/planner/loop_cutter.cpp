#include "planner/loop_cutter.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/invariant.hpp"
#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

// A point on fresh kerf to back up to before linking: position j of the history, `back` mm
// behind the blade, and a lower bound on the whole move (back-up plus shortest Dubins).
struct BackUp {
  size_t j;
  double back, bound;
};

// Back-up points every stride along the history, at most kMaxBackUpRmin Rmin back,
// cheapest lower bound first.
std::vector<BackUp> back_up_points(const PathBuilder& path, const std::vector<size_t>& history,
                                   const geometry::Pose& to, double rmin) {
  std::vector<BackUp> out;
  const bool usable = !history.empty() && geometry::distance(path.pose().p, path.pose_at(history.back()).p) < 1e-9;
  if (!usable) return out;
  const double max_back = tuning::kMaxBackUpRmin * rmin;
  const double stride = std::max(rmin / tuning::kBackUpStridesPerRmin, 1e-3);
  double back = 0.0, last_added = -INFINITY;
  for (size_t j = history.size(); j-- > 0;) {
    if (j + 1 < history.size()) back += geometry::distance(path.pose_at(history[j]).p, path.pose_at(history[j + 1]).p);
    if (back > max_back) break;
    if (back - last_added >= stride || j == 0) {
      out.push_back({j, back, back + shortest_dubins_length(path.pose_at(history[j]), to, rmin)});
      last_added = back;
    }
  }
  std::sort(out.begin(), out.end(), [](const BackUp& a, const BackUp& b) { return a.bound < b.bound; });
  return out;
}

}  // namespace

bool LoopCutter::at(const geometry::Pose& p) const {
  const geometry::Pose& b = path_.pose();
  return geometry::distance(b.p, p.p) <= 1e-6 && std::abs(geometry::wrap_angle(b.theta - p.theta)) <= 1e-6;
}

void LoopCutter::mark(int section, int dir) {
  if (section < 0) return;
  Section& s = (*book_.sections)[static_cast<size_t>(section)];
  if (s.order < 0) {
    s.order = (*book_.next_order)++;
    s.direction = s.type == SectionType::S ? 0 : dir;
  }
}

void LoopCutter::step_to(size_t k, int dir) {
  const int sec = section_of(k);
  path_.step(pose_of(k, dir), dir * sample(k).kappa, move_kind(sample(k).type), sec, 1);
  mark(sec, dir);
}

bool LoopCutter::link(const geometry::Pose& to, MoveKind kind, int section) {
  const Connection c = connect(path_.pose(), to, ctx_);
  if (!c.ok) return false;
  for (const DubinsPath& leg : c.legs) path_.dubins(leg, kind, section);
  KERF_ASSERT(at(to), "a link ends at the pose it was made for");
  return true;
}

bool LoopCutter::link_backing_up(const geometry::Pose& to, MoveKind kind, int section,
                                 std::optional<LinkEnds> record, const std::vector<size_t>& history) {
  double best_total = INFINITY;
  std::optional<BackUp> best;
  Connection best_c;
  for (const BackUp& c : back_up_points(path_, history, to, cfg_.rmin)) {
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
    path_.reverse_along(std::vector<size_t>(history.begin() + static_cast<std::ptrdiff_t>(best->j), history.end()));
  }
  for (const DubinsPath& leg : best_c.legs) path_.dubins(leg, kind, section);
  KERF_ASSERT(at(to), "a link after backing up ends at the pose it was made for");
  if (record && best_c.kind != LinkKind::Direct) {
    Link l;
    l.id = static_cast<int>(book_.links->size());
    l.kind = best_c.kind;
    l.from_section = record->from_section;
    l.to_section = record->to_section;
    l.length = best_c.length;
    book_.links->push_back(l);
  }
  return true;
}

void LoopCutter::retrace_from(size_t from) {
  const std::vector<size_t>& st = path_.kerf_stack();
  const geometry::Pose back_to = path_.pose_at(st[from]);
  path_.reverse_along(std::vector<size_t>(st.begin() + static_cast<std::ptrdiff_t>(from), st.end()));
  KERF_ASSERT(at(back_to), "backing up ends where the retraced kerf began");
}

}  // namespace kerf::planner
