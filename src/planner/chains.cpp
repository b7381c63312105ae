#include "planner/chains.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::planner {
namespace {

// Cuts a reachable chain's tails out of its sequence, each extended by up to `ext` samples.
void make_tails(Chain& c, const std::vector<Sample>& smp, size_t ext_samples) {
  const size_t ext = std::min(ext_samples, (c.jb - c.ja) / 2);
  auto clear_of_c = [&](size_t from, size_t to) {
    for (size_t p = from; p <= to; ++p)
      if (smp[c.seq[p]].type == SectionType::C) return false;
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

}  // namespace

LoopChains make_chains(const LoopSections& sections, double extend) {
  LoopChains out;
  const std::vector<Sample>& smp = sections.samples;
  const auto& runs = sections.runs;
  const size_t n = smp.size();
  size_t first_s = 0;
  while (first_s < runs.size() && runs[first_s].type != SectionType::S) ++first_s;
  if (first_s == runs.size()) return out;
  for (size_t r = 0; r < runs.size(); ++r) {
    const auto& run = runs[(first_s + r) % runs.size()];
    if (run.type == SectionType::S) {
      out.s_runs.push_back(run);
      out.chains.emplace_back();  // the chain after this S run (may stay empty)
      continue;
    }
    for (size_t k = run.first;; k = (k + 1) % n) {
      out.chains.back().seq.push_back(k);
      if (k == run.last) break;
    }
  }
  const size_t ext_samples = static_cast<size_t>(std::ceil(extend / std::max(sections.step, 1e-9)));
  for (Chain& c : out.chains) {
    for (size_t p = 0; p < c.seq.size(); ++p)
      if (smp[c.seq[p]].on_closure) {
        if (!c.reachable) c.ja = p;
        c.jb = p;
        c.reachable = true;
      }
    if (c.reachable && !c.seq.empty()) make_tails(c, smp, ext_samples);
  }
  return out;
}

void trim_tails(std::vector<Chain>& chains) {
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
}

}  // namespace kerf::planner
