#pragma once
// Cubic B-spline (M4) kernel, support 2h (Monaghan & Lattanzio 1985, A&A 149, 135):
//   f(q) = 1 - 3/2 q^2 + 3/4 q^3      for 0 <= q < 1
//          1/4 (2 - q)^3             for 1 <= q < 2
//   W(r, h) = sigma_d / h^d f(r/h), sigma_1 = 2/3, sigma_2 = 10/(7 pi), sigma_3 = 1/pi.
#include <numbers>

namespace shard::kernel {

template <int D> struct CubicSpline {
  static constexpr double support = 2.0; // in units of h
  static constexpr double sigma() {
    if constexpr (D == 1)
      return 2.0 / 3.0;
    else if constexpr (D == 2)
      return 10.0 / (7.0 * std::numbers::pi);
    else
      return 1.0 / std::numbers::pi;
  }
  static constexpr double f(double q) {
    if (q < 1.0)
      return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return 0.25 * t * t * t;
    }
    return 0.0;
  }
  // df/dq
  static constexpr double df(double q) {
    if (q < 1.0)
      return -3.0 * q + 2.25 * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t;
    }
    return 0.0;
  }
};

} // namespace shard::kernel
