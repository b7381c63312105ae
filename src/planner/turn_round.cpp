#include "planner/turn_round.hpp"

#include <algorithm>
#include <cmath>

#include "planner/tuning.hpp"

namespace kerf::planner {
namespace {

double arc(const LoopCutter& cut, const std::vector<size_t>& samples) {
  double len = 0.0;
  for (size_t i = 1; i < samples.size(); ++i) len += geometry::distance(cut.sample(samples[i - 1]).p, cut.sample(samples[i]).p);
  return len;
}

// The middle of chain c in cutting order for direction dir.
std::vector<size_t> middle_of(const Chain& c, int dir) {
  std::vector<size_t> m(c.seq.begin() + static_cast<std::ptrdiff_t>(c.ja),
                        c.seq.begin() + static_cast<std::ptrdiff_t>(c.jb) + 1);
  if (dir < 0) std::reverse(m.begin(), m.end());
  return m;
}

}  // namespace

std::optional<TurnRound> cheapest_turn_round(const LoopCutter& cut, const std::vector<size_t>& kerf, int dir,
                                             const geometry::Pose& goal) {
  struct BackUp {
    size_t pos;
    double back, bound;
  };
  const double rmin = cut.config().rmin;
  const double stride = std::max(rmin / tuning::kBackUpStridesPerRmin, 1e-3);
  std::vector<BackUp> cands;
  double back = 0.0, last_added = -INFINITY;
  for (size_t j = kerf.size(); j-- > 0;) {
    if (j + 1 < kerf.size()) back += geometry::distance(cut.sample(kerf[j]).p, cut.sample(kerf[j + 1]).p);
    if (back > tuning::kMaxBackUpRmin * rmin) break;
    if (back - last_added >= stride || j == 0) {
      cands.push_back({j, back, back + shortest_dubins_length(cut.pose_of(kerf[j], dir), goal, rmin)});
      last_added = back;
    }
  }
  std::sort(cands.begin(), cands.end(), [](const BackUp& a, const BackUp& b) { return a.bound < b.bound; });
  std::optional<TurnRound> best;
  for (const BackUp& b : cands) {
    if (best && b.bound >= best->cost) break;
    const Connection conn = connect(cut.pose_of(kerf[b.pos], dir), goal, cut.context(), ConnectLevel::Single);
    if (conn.ok && (!best || b.back + conn.length < best->cost)) best = TurnRound{b.back + conn.length, b.pos};
  }
  return best;
}

Tail lead_in(const Chain& c, int dir, size_t q) {
  const Tail& far = dir > 0 ? c.tail_b : c.tail_a;
  const size_t j = dir > 0 ? c.jb : c.ja;  // far.samples.front() is c.seq[j]
  Tail lead;
  lead.dir = far.dir;
  for (size_t p = q; p != j; p = dir > 0 ? p + 1 : p - 1) lead.samples.push_back(c.seq[p]);
  const size_t shift = lead.samples.size();
  lead.samples.insert(lead.samples.end(), far.samples.begin(), far.samples.end());
  for (const auto& [pos, list] : far.branches) lead.branches[pos + shift] = list;
  return lead;
}

std::optional<DeadEndFirst> choose_dead_end_first(const LoopCutter& cut, const Chain& c, int dir) {
  const Tail& far = dir > 0 ? c.tail_b : c.tail_a;
  const Tail& other = dir > 0 ? c.tail_a : c.tail_b;
  if (far.samples.size() < 2 || other.samples.empty() || c.jb <= c.ja) return std::nullopt;
  // Middle first: out of the far dead end, then back up along the middle and link.
  const std::optional<TurnRound> middle_first =
      cheapest_turn_round(cut, middle_of(c, dir), dir, cut.pose_of(other.samples.front(), other.dir));
  if (!middle_first) return std::nullopt;
  const double middle_cost = arc(cut, far.samples) + middle_first->cost;
  // Dead end first, begun at q: leads from the junction back into the middle, as far as
  // tails extend (and never across a C sample, which only the C solver cuts).
  const double rmin = cut.config().rmin;
  const double stride = std::max(rmin / tuning::kBackUpStridesPerRmin, 1e-3);
  const size_t j = dir > 0 ? c.jb : c.ja, end = dir > 0 ? c.ja : c.jb;
  std::optional<DeadEndFirst> best;
  double ext = 0.0, last_tried = -INFINITY;
  for (size_t q = j; q != end; q = dir > 0 ? q - 1 : q + 1) {
    if (q != j) ext += geometry::distance(cut.sample(c.seq[q]).p, cut.sample(c.seq[dir > 0 ? q + 1 : q - 1]).p);
    if (ext > tuning::kPassSearchRmin * rmin || cut.sample(c.seq[q]).type == SectionType::C) break;
    // The cut starts there: from the open waste, as a chain's start.
    if (ext - last_tried < stride || !cut.sample(c.seq[q]).on_closure) continue;
    last_tried = ext;
    Tail lead = lead_in(c, dir, q);
    const std::optional<TurnRound> turn =
        cheapest_turn_round(cut, lead.samples, lead.dir, cut.pose_of(c.seq[q], -dir));
    if (turn && turn->cost < (best ? best->turn.cost : middle_cost))
      best = DeadEndFirst{q, std::move(lead), *turn};
  }
  return best;
}

}  // namespace kerf::planner
