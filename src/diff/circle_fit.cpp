#include "diff/circle_fit.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace kerf::diff {
namespace {

// "All the way round": the points' directions from the centre fill this many of 36 sectors
// of 10 degrees; a plan that starts and ends on the circle leaves at most a gap or two.
constexpr int kSectors = 36;
constexpr int kMinSectorsFilled = 34;

}  // namespace

std::optional<Circle> fit_circle(const std::vector<XY>& points) {
  if (points.size() < 3) return std::nullopt;
  // Centred on the mean, so the normal equations stay well conditioned far from the origin.
  double mx = 0.0, my = 0.0;
  for (const XY& p : points) {
    mx += p.x;
    my += p.y;
  }
  mx /= static_cast<double>(points.size());
  my /= static_cast<double>(points.size());
  // x^2 + y^2 + D x + E y + F = 0 in least squares.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const XY& p : points) {
    const double x = p.x - mx, y = p.y - my;
    const Eigen::Vector3d a(x, y, 1.0);
    ata += a * a.transpose();
    atb -= a * (x * x + y * y);
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(ata);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Vector3d s = lu.solve(atb);
  const double cx = -0.5 * s(0), cy = -0.5 * s(1);
  const double r2 = cx * cx + cy * cy - s(2);
  if (!(r2 > 0.0) || !std::isfinite(r2)) return std::nullopt;
  return Circle{cx + mx, cy + my, std::sqrt(r2)};
}

std::optional<Circle> as_one_circle(const std::vector<XY>& points, double tolerance_mm) {
  const auto c = fit_circle(points);
  if (!c) return std::nullopt;
  std::array<bool, kSectors> filled{};
  for (const XY& p : points) {
    const double dx = p.x - c->cx, dy = p.y - c->cy;
    if (std::abs(std::hypot(dx, dy) - c->radius) > tolerance_mm) return std::nullopt;
    const double a = std::atan2(dy, dx) + M_PI;  // [0, 2 pi]
    const int sector = static_cast<int>(a / (2.0 * M_PI) * kSectors) % kSectors;
    filled[static_cast<size_t>(sector)] = true;
  }
  int count = 0;
  for (const bool f : filled) count += f ? 1 : 0;
  if (count < kMinSectorsFilled) return std::nullopt;
  return c;
}

}  // namespace kerf::diff
