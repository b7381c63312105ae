// The drawing's material for check (4) (material.hpp).
#include "check/material.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/ring.hpp"

namespace kerf::check::detail {

Material::Material(const geometry::Outline& o) {
  std::vector<Segment> segs;
  double total = 0.0;
  for (const geometry::Loop& l : o.loops) {
    const size_t n = l.points.size(), first = segs.size();
    for (size_t i = 0; i < n; ++i) {
      segs.push_back({l.points[i], l.points[(i + 1) % n]});
      prev_.push_back(i == 0 ? first + n - 1 : first + i - 1);
      next_.push_back(i + 1 == n ? first : first + i + 1);
      total += geometry::distance(segs.back().a, segs.back().b);
    }
    box_.add(geometry::bounding_box(l.points));
  }
  const double mean = segs.empty() ? 1.0 : total / static_cast<double>(segs.size());
  grid_ = SegmentGrid(segs, std::max(2.0 * mean, 0.2));
  // Horizontal bands for the even-odd ray test; an edge is listed in every band it meets.
  const size_t n = segs.size();
  nbands_ = std::clamp<size_t>(n / 4, 1, 1 << 16);
  band_h_ = std::max(box_.height(), 1e-9) / static_cast<double>(nbands_);
  band_start_.assign(nbands_ + 1, 0);
  auto bands_of = [&](const Segment& s, auto&& emit) {
    const size_t b0 = band(std::min(s.a.y, s.b.y)), b1 = band(std::max(s.a.y, s.b.y));
    for (size_t b = b0; b <= b1; ++b) emit(b);
  };
  for (const Segment& s : segs) bands_of(s, [&](size_t b) { ++band_start_[b + 1]; });
  for (size_t b = 0; b < nbands_; ++b) band_start_[b + 1] += band_start_[b];
  band_items_.resize(band_start_.back());
  std::vector<size_t> fill(band_start_.begin(), band_start_.end() - 1);
  for (size_t k = 0; k < n; ++k) bands_of(segs[k], [&](size_t b) { band_items_[fill[b]++] = k; });
}


bool Material::inside_by_ray(Point p) const {
  if (grid_.empty() || !box_.contains(p)) return false;
  const size_t b = band(p.y);
  bool in = false;
  for (size_t k = band_start_[b]; k < band_start_[b + 1]; ++k) {
    const Segment& s = grid_.segments()[band_items_[k]];
    if ((s.a.y > p.y) != (s.b.y > p.y)) {
      const double x = s.a.x + (p.y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

bool Material::inside_by_nearest(Point q, const SegmentHit& h) const {
  const Segment& s = grid_.segments()[h.index];
  const Point d = s.b - s.a;
  if (h.u > 0.0 && h.u < 1.0) return geometry::cross(d, q - s.a) > 0.0;
  const bool at_a = h.u <= 0.0;
  const Point v = at_a ? s.a : s.b;
  const Segment& in = at_a ? grid_.segments()[prev_[h.index]] : s;
  const Segment& out = at_a ? s : grid_.segments()[next_[h.index]];
  const Point din = in.b - in.a, dout = out.b - out.a;
  const double turn = geometry::cross(din, dout);
  const bool left_in = geometry::cross(din, q - v) > 0.0, left_out = geometry::cross(dout, q - v) > 0.0;
  if (turn > 0.0) return left_in && left_out;  // convex corner: the wedge is an intersection
  if (turn < 0.0) return left_in || left_out;  // reflex corner: a union
  return left_out;
}

double Material::distance_up_to(Point q, double from, double cap) const {
  for (double r = std::max(from, grid_.cell()); ; r *= 2.0) {
    const double rr = std::min(r, cap);
    if (auto h = grid_.nearest(q, rr)) return h->distance;
    if (rr >= cap) return cap;
  }
}

}  // namespace kerf::check::detail
