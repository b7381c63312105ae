// Label placement by least hidden ink (report_ink.hpp).
#include "exporters/report_ink.hpp"

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

namespace kerf::exporters::detail {

Point best_spot(const InkGrid& grid, const std::vector<Point>& candidates, double w, double h) {
  Point best = candidates.front();
  double best_cost = 1e300;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const double c = grid.cost(around(candidates[i], w, h)) * 10.0 + static_cast<double>(i);
    if (c < best_cost) {
      best_cost = c;
      best = candidates[i];
    }
  }
  return best;
}

namespace {

// The first group whose first point lies within gap of p, by trying every group in order.
size_t first_near(const std::vector<Point>& centres, Point p, double gap) {
  size_t k = 0;
  while (k < centres.size() && geometry::distance(centres[k], p) > gap) ++k;
  return k;
}

// Groups' first points by square cells of 2 gap: a point within gap of p lies in p's cell or
// one of the eight round it (the coordinates' difference is at most half a cell, and the
// rounding of the division far less than the other half).
class CentreCells {
 public:
  explicit CentreCells(double gap) : cell_(2.0 * gap) {}
  // The smallest group index near p that first_near would find, or `none`.
  size_t first_near(const std::vector<Point>& centres, Point p, double gap, size_t none) const {
    const auto [i, j] = cell_of(p);
    size_t best = none;
    for (int64_t dj = -1; dj <= 1; ++dj)
      for (int64_t di = -1; di <= 1; ++di) {
        const uint64_t c = key(i + di, j + dj);
        if (!maybe_taken(c)) continue;
        const auto it = cells_.find(c);
        if (it == cells_.end()) continue;
        for (size_t k : it->second) {
          if (k >= best) break;  // indices ascend within a cell
          if (!(geometry::distance(centres[k], p) > gap)) best = k;
        }
      }
    return best;
  }
  void add(Point p, size_t k) {
    const auto [i, j] = cell_of(p);
    const uint64_t c = key(i, j);
    cells_[c].push_back(k);
    bits_[bit(c) / 64] |= uint64_t{1} << (bit(c) % 64);
  }

 private:
  // Far points share the outermost cells: more candidates to try, never one missed.
  static int64_t clamped(double v) {
    constexpr double kMax = 1e15;
    return static_cast<int64_t>(std::floor(std::clamp(v, -kMax, kMax)));
  }
  std::pair<int64_t, int64_t> cell_of(Point p) const { return {clamped(p.x / cell_), clamped(p.y / cell_)}; }
  static uint64_t key(int64_t i, int64_t j) {
    return static_cast<uint64_t>(i) * 0x9E3779B97F4A7C15ull ^ static_cast<uint64_t>(j);
  }
  // A cell whose bit is clear holds no group: most cells round a point are empty (a part
  // page's marks lie far apart), and the bit spares the hash lookup.
  static constexpr size_t kBits = 4096;
  static size_t bit(uint64_t c) { return static_cast<size_t>((c * 0xD6E8FEB86659FD93ull) >> 52); }
  bool maybe_taken(uint64_t c) const { return (bits_[bit(c) / 64] >> (bit(c) % 64)) & 1u; }

  double cell_;
  std::unordered_map<uint64_t, std::vector<size_t>> cells_;
  std::vector<uint64_t> bits_ = std::vector<uint64_t>(kBits / 64, 0);
};

}  // namespace

std::vector<std::vector<size_t>> cluster_points(const std::vector<std::optional<Point>>& points, double gap) {
  std::vector<std::vector<size_t>> groups;
  std::vector<Point> centres;
  // The sheet's part pages cluster ~600 pilot holes each: trying every group for every point
  // was a fifth of its PDF. Cells give the same groups; a position that is not finite, or a
  // gap that is not positive, takes the plain scan (its distances decide in their own way).
  bool plain = !(gap > 0.0) || !std::isfinite(gap);
  for (const auto& p : points) plain = plain || (p && !(std::isfinite(p->x) && std::isfinite(p->y)));
  CentreCells cells(plain ? 1.0 : gap);
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i]) continue;
    const Point p = *points[i];
    const size_t k = plain ? first_near(centres, p, gap) : cells.first_near(centres, p, gap, centres.size());
    if (k == centres.size()) {
      groups.emplace_back();
      centres.push_back(p);
      if (!plain) cells.add(p, k);
    }
    groups[k].push_back(i);
  }
  return groups;
}

}  // namespace kerf::exporters::detail
