#include "view/decimate.hpp"

#include <cmath>
#include <utility>

namespace kerf::view {
namespace {

// The largest error of the rows strictly between a and b, as a multiple of each channel's
// tolerance, and the row where it is.
std::pair<double, size_t> worst_between(const std::vector<double>& t, const std::vector<Channel>& channels,
                                        size_t a, size_t b) {
  double worst = 0.0;
  size_t where = a;
  const double span = t[b] - t[a];
  for (size_t i = a + 1; i < b; ++i) {
    // Rows at one time (a change of kind recorded twice) interpolate by index instead.
    const double u = span > 0.0 ? (t[i] - t[a]) / span
                                : static_cast<double>(i - a) / static_cast<double>(b - a);
    for (const Channel& c : channels) {
      const std::vector<double>& v = *c.values;
      const double err = std::abs(v[i] - (v[a] + u * (v[b] - v[a])));
      const double ratio = c.tolerance > 0.0 ? err / c.tolerance : (err > 0.0 ? HUGE_VAL : 0.0);
      if (ratio > worst) worst = ratio, where = i;
    }
  }
  return {worst, where};
}

void simplify(const std::vector<double>& t, const std::vector<Channel>& channels, size_t first, size_t last,
              std::vector<bool>& keep) {
  std::vector<std::pair<size_t, size_t>> todo{{first, last}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    if (b <= a + 1) continue;
    const auto [worst, where] = worst_between(t, channels, a, b);
    if (worst <= 1.0) continue;
    keep[where] = true;
    todo.push_back({a, where});
    todo.push_back({where, b});
  }
}

}  // namespace

std::vector<size_t> decimate(const std::vector<double>& t, const std::vector<Channel>& channels,
                             const std::vector<bool>& forced) {
  const size_t n = t.size();
  if (n == 0) return {};
  std::vector<bool> keep(forced);
  keep.resize(n, false);
  keep.front() = keep.back() = true;
  size_t a = 0;
  for (size_t i = 1; i < n; ++i)
    if (keep[i]) {
      simplify(t, channels, a, i, keep);
      a = i;
    }
  std::vector<size_t> out;
  for (size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(i);
  return out;
}

}  // namespace kerf::view
