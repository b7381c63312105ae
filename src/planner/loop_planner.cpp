#include "planner/loop_planner.hpp"

#include <algorithm>
#include <optional>

#include "geometry/invariant.hpp"
#include "planner/c_section.hpp"
#include "planner/chains.hpp"
#include "planner/i_section.hpp"
#include "planner/order.hpp"
#include "planner/s_section.hpp"
#include "planner/tuning.hpp"
#include "planner/turn_round.hpp"

namespace kerf::planner {
namespace {

using geometry::Pose;
using Reach = std::function<bool(const Pose&)>;

// Follows samples seq[0..] in direction dir from pose_of(seq[0], dir): O and I samples are
// stepped along, C runs handed to the C solver. Returns how many samples were reached
// (stops where a C run's link onwards cannot be made).
size_t follow(LoopCutter& cut, const std::vector<size_t>& seq, int dir) {
  size_t i = 1;
  while (i < seq.size()) {
    if (cut.sample(seq[i]).type != SectionType::C) {
      cut.step_to(seq[i], dir);
      ++i;
      continue;
    }
    size_t i2 = i;
    while (i2 + 1 < seq.size() && cut.sample(seq[i2 + 1]).type == SectionType::C) ++i2;
    const std::vector<size_t> cs(seq.begin() + static_cast<std::ptrdiff_t>(i),
                                 seq.begin() + static_cast<std::ptrdiff_t>(i2) + 1);
    std::optional<size_t> next;
    if (i2 + 1 < seq.size()) next = seq[i2 + 1];
    if (!cut_c_section(cut, cs, next, dir)) return i;
    i = i2 + (next ? 2 : 1);
  }
  return seq.size();
}

// No S section: one pass round the loop from an on-closure sample back to it, starting
// where an O run begins if there is one.
LoopOutcome cut_cyclic(LoopCutter& cut, const Reach& reach) {
  const size_t n = cut.size();
  size_t k0 = n;
  for (size_t k = 0; k < n && k0 == n; ++k)
    if (cut.sample(k).type == SectionType::O && cut.sample((k + n - 1) % n).type != SectionType::O) k0 = k;
  for (size_t k = 0; k < n && k0 == n; ++k)
    if (cut.sample(k).type == SectionType::O) k0 = k;
  for (size_t k = 0; k < n && k0 == n; ++k)
    if (cut.sample(k).on_closure) k0 = k;
  if (!reach(cut.pose_of(k0, 1))) return LoopOutcome::NoEntry;
  std::vector<size_t> seq;
  for (size_t i = 0; i <= n; ++i) seq.push_back((k0 + i) % n);
  cut.mark(cut.section_of(k0), 1);
  follow(cut, seq, 1);
  return LoopOutcome::Planned;
}

// Branches for every S run, from the tails on either side of it.
void plan_branches(LoopCutter& cut, LoopChains& lc) {
  const size_t m = lc.chains.size();
  for (size_t i = 0; i < m; ++i) {
    Chain& before = lc.chains[(i + m - 1) % m];
    Chain& after = lc.chains[i];
    std::vector<Tail*> tails;
    if (before.reachable) tails.push_back(&before.tail_b);
    if (after.reachable) tails.push_back(&after.tail_a);
    std::vector<BranchAnchor> anchors;
    for (const Tail* t : tails) anchors.push_back(t->anchor(cut));
    SSectionInput in;
    in.curve = &cut.curve();
    const LoopSections::Run& run = lc.s_runs[i];
    for (size_t k = run.first;; k = (k + 1) % cut.size()) {
      in.run.push_back(cut.sample(k));
      if (k == run.last) break;
    }
    in.section = cut.section_of(run.first);
    in.step = cut.step();
    for (AnchoredBranch& b : plan_s_section(in, anchors, cut.config(), cut.waste()))
      tails[b.anchor]->branches[b.pos].push_back(std::move(b.branch));
  }
}

// One chain in direction dir, the blade at its start: the middle, then both dead ends.
// Returns the section of the last dead end cut, if any.
std::optional<int> cut_chain(LoopCutter& cut, const Chain& c, int dir) {
  std::vector<size_t> middle(c.seq.begin() + static_cast<std::ptrdiff_t>(c.ja),
                             c.seq.begin() + static_cast<std::ptrdiff_t>(c.jb) + 1);
  if (dir < 0) std::reverse(middle.begin(), middle.end());
  if (follow(cut, middle, dir) < middle.size()) return std::nullopt;
  const Tail& first = dir > 0 ? c.tail_b : c.tail_a;
  const Tail& second = dir > 0 ? c.tail_a : c.tail_b;
  std::optional<int> last;
  if (cut_i_section(cut, first) && !first.samples.empty()) last = cut.section_of(first.samples.front());
  if (!second.samples.empty()) {
    const int sec2 = cut.section_of(second.samples.front());
    const int sec1 = first.samples.empty() ? -1 : cut.section_of(first.samples.back());
    if (cut.link_backing_up(cut.pose_of(second.samples.front(), second.dir), MoveKind::Link, -1,
                            LinkEnds{sec1, sec2}, cut.path().kerf_stack())) {
      cut.mark(sec2, second.dir);
      if (cut_i_section(cut, second)) last = sec2;
    }
  }
  return last;
}

// Chain c dead end first (turn_round.hpp), the blade at the lead's start: the lead, backing
// up inside it, the turn-round to where it began, then the middle in the other direction
// and the other dead end. Returns the section of the last dead end cut.
std::optional<int> cut_dead_end_first(LoopCutter& cut, const Chain& c, int dir, const DeadEndFirst& d) {
  cut_i_section(cut, d.lead, DeadEndExit::Stay);
  const std::vector<size_t>& st = cut.path().kerf_stack();
  cut.retrace_from(st.size() - d.lead.samples.size() + d.turn.back_to);
  const size_t kq = c.seq[d.q];
  const bool linked = cut.link_backing_up(cut.pose_of(kq, -dir), MoveKind::Link, -1,
                                          LinkEnds{cut.section_of(d.lead.samples.back()), cut.section_of(kq)}, {});
  // The same link as the estimate's: connect() is deterministic.
  KERF_ASSERT(linked, "the turn-round of a dead end cut first links as estimated");
  if (!linked) return std::nullopt;
  std::vector<size_t> middle;
  for (size_t p = d.q;; p = dir > 0 ? p - 1 : p + 1) {
    middle.push_back(c.seq[p]);
    if (p == (dir > 0 ? c.ja : c.jb)) break;
  }
  if (follow(cut, middle, -dir) < middle.size()) return cut.section_of(d.lead.samples.back());
  const Tail& last = dir > 0 ? c.tail_a : c.tail_b;
  if (!cut_i_section(cut, last)) return cut.section_of(d.lead.samples.back());
  return cut.section_of(last.samples.front());
}

LoopOutcome cut_with_s_sections(LoopCutter& cut, const Reach& reach) {
  LoopChains lc = make_chains(cut.sections(), tuning::kPassSearchRmin * cut.config().rmin);
  plan_branches(cut, lc);
  trim_tails(lc.chains);
  std::vector<ChainStarts> starts;
  for (const Chain& c : lc.chains) {
    ChainStarts s;
    s.reachable = c.reachable;
    if (c.reachable) {
      s.forwards = cut.sample(c.seq[c.ja]).p;
      s.backwards = cut.sample(c.seq[c.jb]).p;
    }
    starts.push_back(s);
  }
  bool started = false;  // the blade is on this loop
  bool entered = false;  // it has been
  bool left = false;     // a link has left the chain it entered at
  int last_section = -1;
  for (const ChainVisit& v : order_chains(starts)) {
    const Chain& c = lc.chains[v.chain];
    const size_t k0 = v.dir > 0 ? c.seq[c.ja] : c.seq[c.jb];
    const Pose s = cut.pose_of(k0, v.dir);
    if (started) {
      if (cut.link_backing_up(s, MoveKind::Link, -1, LinkEnds{last_section, cut.section_of(k0)},
                              cut.path().kerf_stack()))
        left = true;
      else if (left)
        continue;
      else {
        started = false;  // hemmed in where it entered (a crest of a noisy curve): enter again here
        last_section = -1;
      }
    }
    if (!started) {
      // Where the cut starts, the start is free: a dead end may come first if that turns
      // round for less.
      if (const std::optional<DeadEndFirst> d = choose_dead_end_first(cut, c, v.dir);
          d && reach(cut.pose_of(d->lead.samples.front(), d->lead.dir))) {
        started = entered = true;
        left = false;
        if (const std::optional<int> last = cut_dead_end_first(cut, c, v.dir, *d)) last_section = *last;
        continue;
      }
      if (!reach(s)) {
        if (!entered) return LoopOutcome::NoEntry;
        continue;
      }
      started = entered = true;
      left = false;
    }
    if (const std::optional<int> last = cut_chain(cut, c, v.dir)) last_section = *last;
  }
  return entered ? LoopOutcome::Planned : LoopOutcome::NoEntry;
}

}  // namespace

LoopOutcome LoopPlanner::plan(const LoopInput& in, PathBuilder& path, const LoopBookkeeping& book,
                              const Reach& reach) const {
  LoopCutter cut(in, cfg_, waste_, ctx_, path, book);
  const std::vector<Sample>& smp = in.sections->samples;
  if (std::none_of(smp.begin(), smp.end(), [](const Sample& s) { return s.on_closure; })) return LoopOutcome::NoEntry;
  if (std::none_of(smp.begin(), smp.end(), [](const Sample& s) { return s.type == SectionType::S; }))
    return cut_cyclic(cut, reach);
  return cut_with_s_sections(cut, reach);
}

}  // namespace kerf::planner
