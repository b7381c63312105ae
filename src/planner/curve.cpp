#include "planner/curve.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::planner {

Curve::Curve(const geometry::Polyline& ring, double into_material, double into_waste, double corner_angle)
    : ring_(ring) {
  const size_t n = ring_.size();
  start_.resize(n);
  len_.resize(n);
  phi_.resize(n);
  spread_.assign(n, 0.0);
  corner_.assign(n, false);
  double s = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const geometry::Point d = ring_[(i + 1) % n] - ring_[i];
    start_[i] = s;
    len_[i] = geometry::norm(d);
    s += len_[i];
    const double a = std::atan2(d.y, d.x);
    phi_[i] = i == 0 ? a : phi_[i - 1] + geometry::wrap_angle(a - phi_[i - 1]);
  }
  length_ = s;
  // Vertex i joins edge i-1 to edge i; vertex 0 closes the loop.
  for (size_t i = 0; i < n; ++i) {
    const double turn = turn_at(i);
    if (std::abs(turn) > corner_angle) {
      corner_[i] = true;
      corner_s_.push_back(start_[i]);
    } else if (turn != 0.0) {
      // A fillet of half-width w passes about w*|turn|/4 from its vertex.
      const double by_deviation = 4.0 * (turn > 0 ? into_material : into_waste) / std::abs(turn);
      spread_[i] = std::min({0.5 * len_[(i + n - 1) % n], 0.5 * len_[i], by_deviation});
    }
  }
  total_turn_ = phi_[n - 1] - phi_[0] + geometry::wrap_angle(phi_[0] - phi_[n - 1]);
}

double Curve::turn_at(size_t v) const {
  const size_t n = ring_.size();
  return v == 0 ? geometry::wrap_angle(phi_[0] - phi_[n - 1]) : phi_[v] - phi_[v - 1];
}

double Curve::wrap(double s) const {
  double w = std::fmod(s, length_);
  if (w < 0) w += length_;
  return w;
}

size_t Curve::edge_at(double s) const {
  auto it = std::upper_bound(start_.begin(), start_.end(), s);
  return static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - start_.begin()) - 1));
}

namespace {
// Point on the fillet of a vertex v joining direction phi_in to phi_in + turn, at fraction f
// of its parameter span (the fillet starts w before v on the incoming edge).
geometry::Point fillet_point(geometry::Point v, double phi_in, double turn, double w, double f) {
  const geometry::Point t_in{std::cos(phi_in), std::sin(phi_in)};
  const geometry::Point start = v - w * t_in;
  const double a = f * turn;
  if (std::abs(turn) < 1e-12) return start + (2.0 * w * f) * t_in;
  // Radius of the arc tangent to both edges at distance w from the vertex.
  const double r = w / std::tan(0.5 * std::abs(turn));
  const double side = turn > 0 ? 1.0 : -1.0;
  const geometry::Point normal{-side * t_in.y, side * t_in.x};
  const geometry::Point centre = start + r * normal;
  const double a0 = std::atan2(start.y - centre.y, start.x - centre.x);
  return centre + r * geometry::Point{std::cos(a0 + a), std::sin(a0 + a)};
}
}  // namespace

geometry::Point Curve::point_at(double s) const {
  s = wrap(s);
  const size_t i = edge_at(s);
  const size_t n = ring_.size();
  const size_t j = (i + 1) % n;
  const double from_start = s - start_[i], to_end = start_[i] + len_[i] - s;
  if (spread_[i] > 0 && from_start < spread_[i]) {
    const double turn = turn_at(i);
    const double phi_in = phi_[i] - turn;
    return fillet_point(ring_[i], phi_in, turn, spread_[i], 0.5 + 0.5 * from_start / spread_[i]);
  }
  if (spread_[j] > 0 && to_end < spread_[j]) {
    const double turn = turn_at(j);
    return fillet_point(ring_[j], phi_[i], turn, spread_[j], 0.5 - 0.5 * to_end / spread_[j]);
  }
  return on_edge(i, s);
}

geometry::Point Curve::on_edge(size_t i, double s) const {
  const size_t j = (i + 1) % ring_.size();
  const double t = len_[i] > 0 ? (s - start_[i]) / len_[i] : 0.0;
  return ring_[i] + t * (ring_[j] - ring_[i]);
}

geometry::Point Curve::drawn_point_at(double s) const {
  s = wrap(s);
  return on_edge(edge_at(s), s);
}

std::vector<geometry::Point> Curve::drawn_points(double step, size_t count) const {
  std::vector<geometry::Point> out;
  out.reserve(count);
  size_t i = 0;
  for (size_t k = 0; k < count; ++k) {
    const double raw = step * static_cast<double>(k);
    // fmod leaves s in [0, length) as it is; the walk needs s not to go back.
    const double s = raw >= 0 && raw < length_ ? raw : wrap(raw);
    if (s < start_[i]) i = edge_at(s);
    while (i + 1 < start_.size() && start_[i + 1] <= s) ++i;  // edge_at's edge: the last starting at or before s
    out.push_back(on_edge(i, s));
  }
  return out;
}

double Curve::theta_unwrapped(double s) const {
  const size_t n = ring_.size();
  const size_t i = edge_at(s);
  // Edge i's direction, plus the part of the two fillets at its ends that reaches into it.
  double th = phi_[i];
  const double from_start = s - start_[i];
  const double to_end = start_[i] + len_[i] - s;
  if (spread_[i] > 0 && from_start < spread_[i]) {
    const double turn = turn_at(i);
    th -= turn * 0.5 * (spread_[i] - from_start) / spread_[i];
  }
  const size_t j = (i + 1) % n;
  if (spread_[j] > 0 && to_end < spread_[j]) {
    const double turn = turn_at(j);
    th += turn * 0.5 * (spread_[j] - to_end) / spread_[j];
  }
  return th;
}

double Curve::heading_at(double s) const {
  const double turns = std::floor(s / length_);
  return theta_unwrapped(wrap(s)) + turns * total_turn_;
}

double Curve::curvature_at(double s, double w) const {
  return (heading_at(s + w) - heading_at(s - w)) / (2.0 * w);
}

double Curve::edge_length_at(double s) const { return len_[edge_at(wrap(s))]; }

double Curve::chord_heading(double a, double b) const {
  const geometry::Point d = point_at(b) - point_at(a);
  const double mid = heading_at(0.5 * (a + b));
  return mid + geometry::wrap_angle(std::atan2(d.y, d.x) - mid);
}

}  // namespace kerf::planner
