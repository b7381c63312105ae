// One RK4 step of the differential-drive model, in closed form, with the derivatives the MPC
// needs.
//
// The model (states x, y, theta of the point midway between the wheels; inputs the wheel
// speeds l, r held over the step) is
//   x' = v cos(theta), y' = v sin(theta), theta' = w,  v = (l + r) / 2, w = (r - l) / d.
// theta' is constant over a step, so RK4's two midpoint stages coincide and one step of
// length h is
//   theta+ = theta + h w
//   x+ = x + (h/6) v C(theta, w),  C = cos(theta) + 4 cos(theta + h w / 2) + cos(theta + h w)
//   y+ = y + (h/6) v S(theta, w),  S = the same with sin.
// This header gives C and S with their first and second partial derivatives in theta and w.
// It does NOT integrate the continuous model exactly (that is an arc); the MPC predicts with
// RK4 as the controller design says, and the difference is O(h^5) per step.
#pragma once

#include <cmath>

namespace kerf::executor::mpc_detail {

// C, S and their partial derivatives in theta (t) and w at one step.
struct Rk4Terms {
  double c = 0.0, s = 0.0;          // C, S
  double c_w = 0.0, s_w = 0.0;      // dC/dw, dS/dw            (dC/dt = -S, dS/dt = C)
  double c_ww = 0.0, s_ww = 0.0;    // d2C/dw2, d2S/dw2        (d2C/dt2 = -C, d2S/dt2 = -S)
  double c_wt = 0.0, s_wt = 0.0;    // d2C/dw dt, d2S/dw dt
};

inline Rk4Terms rk4_terms(double theta, double w, double h) {
  const double c0 = std::cos(theta), s0 = std::sin(theta);
  const double c1 = std::cos(theta + 0.5 * h * w), s1 = std::sin(theta + 0.5 * h * w);
  const double c2 = std::cos(theta + h * w), s2 = std::sin(theta + h * w);
  Rk4Terms t;
  t.c = c0 + 4.0 * c1 + c2;
  t.s = s0 + 4.0 * s1 + s2;
  t.c_w = -2.0 * h * s1 - h * s2;
  t.s_w = 2.0 * h * c1 + h * c2;
  t.c_ww = -h * h * (c1 + c2);
  t.s_ww = -h * h * (s1 + s2);
  t.c_wt = -2.0 * h * c1 - h * c2;
  t.s_wt = -2.0 * h * s1 - h * s2;
  return t;
}

// The state after one RK4 step from (x, y, theta) with wheel speeds (l, r), step h, wheel
// base d (mm, mm/s, s).
struct StateXyt {
  double x = 0.0, y = 0.0, theta = 0.0;
};

inline StateXyt rk4_step(const StateXyt& s, double left, double right, double h, double d) {
  const double v = 0.5 * (left + right);
  const double w = (right - left) / d;
  const Rk4Terms t = rk4_terms(s.theta, w, h);
  return {s.x + h / 6.0 * v * t.c, s.y + h / 6.0 * v * t.s, s.theta + h * w};
}

}  // namespace kerf::executor::mpc_detail
