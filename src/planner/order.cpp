#include "planner/order.hpp"

#include <cmath>

namespace kerf::planner {

std::vector<ChainVisit> order_chains(const std::vector<ChainStarts>& chains) {
  std::vector<ChainVisit> out;
  const size_t m = chains.size();
  std::vector<bool> done(m, false);
  geometry::Point at{};
  for (size_t count = 0; count < m; ++count) {
    ChainVisit best{m, 1};
    double best_d = INFINITY;
    for (size_t i = 0; i < m; ++i) {
      if (done[i] || !chains[i].reachable) continue;
      for (int dir : {1, -1}) {
        const geometry::Point s = dir > 0 ? chains[i].forwards : chains[i].backwards;
        const double d = out.empty() ? 0.0 : geometry::distance(at, s);
        if (d < best_d) {
          best_d = d;
          best = {i, dir};
        }
      }
    }
    if (best.chain == m) break;
    done[best.chain] = true;
    out.push_back(best);
    at = best.dir > 0 ? chains[best.chain].forwards : chains[best.chain].backwards;
  }
  return out;
}

}  // namespace kerf::planner
