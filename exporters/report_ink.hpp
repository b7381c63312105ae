// Internal to kerf_exporter_report: where the page already carries ink, so that labels, badges
// and insets go where they hide nothing. Use: mark what is drawn (mark_line, mark_rect), then
// ask cost(box) of candidate boxes, or best_spot() of a list; freeze() before many queries on
// a grid that no longer changes.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "exporters/report_page.hpp"

namespace kerf::exporters::detail {

// Which parts of the page already carry ink, in 3 pt cells, so that labels and badges go
// where they hide nothing. Cells outside `bounds` count as taken.
class InkGrid {
 public:
  explicit InkGrid(Rect bounds) : b_(bounds) {
    // Whole cells only: a label may not hang over the map's edge.
    nx_ = std::max(1, static_cast<int>(std::floor(b_.w / kCell)));
    ny_ = std::max(1, static_cast<int>(std::floor(b_.h / kCell)));
    v_.assign(static_cast<size_t>(nx_ * ny_), 0);
  }

  // Discs of r cells every half cell along the line. What it skips changes nothing: a
  // segment whose discs all fall off the grid, a disc on the cell of the one before it.
  void mark_line(const Polyline& page, double width) {
    const int r = static_cast<int>(std::ceil(0.5 * width / kCell - 0.5));
    const double reach = (r + 1) * kCell;  // a disc centred further off the grid marks nothing
    const double x0 = b_.x - reach, x1 = b_.x + nx_ * kCell + reach;
    const double y0 = b_.y - reach, y1 = b_.y + ny_ * kCell + reach;
    int last_i = 0, last_j = 0;
    bool have_last = false;
    for (size_t i = 0; i < page.size(); ++i) {
      const Point a = page[i], b = i + 1 < page.size() ? page[i + 1] : page[i];
      if (std::max(a.x, b.x) < x0 || std::min(a.x, b.x) > x1 || std::max(a.y, b.y) < y0 || std::min(a.y, b.y) > y1) {
        have_last = false;
        continue;
      }
      // Most segments of a dense drawing are shorter than a half cell: one step, no hypot.
      const bool short_one = std::abs(b.x - a.x) + std::abs(b.y - a.y) <= kShortSegment;
      const double d = short_one ? 0.0 : geometry::distance(a, b);
      const int steps = short_one ? 1 : std::max(1, static_cast<int>(std::ceil(d / (0.5 * kCell))));
      for (int k = 0; k <= steps; ++k) {
        const Point p = a + (b - a) * (static_cast<double>(k) / steps);
        const int ci = cx(p.x), cj = cy(p.y);
        if (have_last && ci == last_i && cj == last_j) continue;
        mark_disc(ci, cj, r);
        last_i = ci, last_j = cj, have_last = true;
      }
    }
  }
  void mark_rect(const Rect& r) {
    for (int j = cy(r.y); j <= cy(r.y + r.h); ++j)
      for (int i = cx(r.x); i <= cx(r.x + r.w); ++i) set(i, j);
  }
  // Taken cells under r; cells off the grid count 40 times: labels stay on the map.
  int cost(const Rect& r) const {
    const int i0 = cx(r.x), i1 = cx(r.x + r.w), j0 = cy(r.y), j1 = cy(r.y + r.h);
    if (!sum_.empty() && inside(i0, j0) && inside(i1, j1)) return sum(i1 + 1, j1 + 1) - sum(i0, j1 + 1) - sum(i1 + 1, j0) + sum(i0, j0);
    int n = 0;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) n += taken(i, j) ? (inside(i, j) ? 1 : 40) : 0;
    return n;
  }
  // Summed-area table for many queries over a grid that no longer changes.
  void freeze() {
    sum_.assign(static_cast<size_t>((nx_ + 1) * (ny_ + 1)), 0);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        sum_[idx(i + 1, j + 1)] = v_[static_cast<size_t>(j * nx_ + i)] + sum(i, j + 1) + sum(i + 1, j) - sum(i, j);
  }

 private:
  static constexpr double kCell = 3.0;
  // |dx| + |dy| up to this gives a hypot below a half cell, so one step (with room for rounding).
  static constexpr double kShortSegment = 0.45 * kCell;
  int cx(double x) const { return static_cast<int>(std::floor((x - b_.x) / kCell)); }
  int cy(double y) const { return static_cast<int>(std::floor((y - b_.y) / kCell)); }
  size_t idx(int i, int j) const { return static_cast<size_t>(j * (nx_ + 1) + i); }
  int sum(int i, int j) const { return sum_[idx(i, j)]; }
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx_ && j < ny_; }
  bool taken(int i, int j) const { return !inside(i, j) || v_[static_cast<size_t>(j * nx_ + i)] != 0; }
  void set(int i, int j) {
    if (inside(i, j)) v_[static_cast<size_t>(j * nx_ + i)] = 1;
  }
  void mark_disc(int i0, int j0, int r) {
    for (int j = j0 - r; j <= j0 + r; ++j)
      for (int i = i0 - r; i <= i0 + r; ++i) set(i, j);
  }

  Rect b_;
  int nx_ = 0, ny_ = 0;
  std::vector<unsigned char> v_;
  std::vector<int> sum_;
};

// Of candidate centres (in order of preference), the one whose w x h box hides least ink.
Point best_spot(const InkGrid& grid, const std::vector<Point>& candidates, double w, double h);

// Points closer than `gap` on the page share one mark: each point joins the first group
// (in the order the groups began) whose first point lies within `gap` of it, or begins one.
// Returns the groups as indices into `points`, skipping points without a position.
std::vector<std::vector<size_t>> cluster_points(const std::vector<std::optional<Point>>& points, double gap);

template <typename T, typename Pos>
std::vector<std::vector<const T*>> cluster(const std::vector<T>& items, Pos pos, double gap) {
  std::vector<std::optional<Point>> points;
  points.reserve(items.size());
  for (const T& it : items) points.push_back(pos(it));
  std::vector<std::vector<const T*>> groups;
  for (const auto& members : cluster_points(points, gap)) {
    groups.emplace_back();
    for (size_t i : members) groups.back().push_back(&items[i]);
  }
  return groups;
}

}  // namespace kerf::exporters::detail
