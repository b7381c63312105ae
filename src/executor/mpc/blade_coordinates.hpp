// The change of variables that turns the blade's constraints into bounds.
//
// With c = d / (2 Rmin), the blade's limits on one step's wheel speeds (l, r) are linear:
// forward |r - l| <= c (r + l), reverse |r - l| <= -c (r + l). With
//   a = (l - r) + c (l + r) = (1 + c) l - (1 - c) r,
//   b = (r - l) + c (l + r) = (1 + c) r - (1 - c) l,
// forward is a >= 0 and b >= 0, reverse a <= 0 and b <= 0 (a = 0 or b = 0 is a turn of
// radius Rmin). The map is invertible (determinant 4c):
//   l = ((1 + c) a + (1 - c) b) / (4c),  r = ((1 - c) a + (1 + c) b) / (4c),
// and v = (l + r)/2 = (a + b) / (4c), w = (r - l)/d = (b - a) / (2d).
// The wheel bounds |l|, |r| <= wheel_max become the box |a|, |b| <= box_limit(), the largest
// box whose image stays within the wheel bounds: it gives up a little top speed (about 1 %
// straight ahead when c > 1; on the tightest turns when c < 1), nothing at cutting speeds.
// It does NOT check that c > 0 (the controller validates Rmin and d).
#pragma once

#include <Eigen/Dense>

#include <algorithm>

#include "executor/mpc/mpc.hpp"

namespace kerf::executor::mpc_detail {

struct BladeCoordinates {
  double c;  // d / (2 Rmin)

  // T: (l, r) = T (a, b).
  Eigen::Matrix2d to_wheels() const {
    const double k = 1.0 / (4.0 * c);
    return (Eigen::Matrix2d() << k * (1.0 + c), k * (1.0 - c), k * (1.0 - c), k * (1.0 + c))
        .finished();
  }
  WheelSpeeds wheels(double a, double b) const {
    const double k = 1.0 / (4.0 * c);
    return {k * ((1.0 + c) * a + (1.0 - c) * b), k * ((1.0 - c) * a + (1.0 + c) * b)};
  }
  Eigen::Vector2d from_wheels(const WheelSpeeds& u) const {
    return {(1.0 + c) * u.left - (1.0 - c) * u.right, (1.0 + c) * u.right - (1.0 - c) * u.left};
  }
  // The bound on |a| and |b| that keeps |l|, |r| <= wheel_max over the whole box.
  double box_limit(double wheel_max) const {
    return 4.0 * c * wheel_max / ((1.0 + c) + std::max(0.0, 1.0 - c));
  }
};

}  // namespace kerf::executor::mpc_detail
