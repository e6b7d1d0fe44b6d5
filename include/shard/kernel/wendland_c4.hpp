#pragma once
// Wendland C4 kernel, support 2h (Wendland 1995; normalisation of Dehnen & Aly 2012), s = q/2:
//   1D: f = (1 - s)^5 (1 + 5 s + 8 s^2),            sigma_1 = 3/4
//   2D, 3D: f = (1 - s)^6 (1 + 6 s + 35/3 s^2),     sigma_2 = 9/(4 pi),  sigma_3 = 495/(256 pi)
#include <numbers>

namespace shard::kernel {

template <int D> struct WendlandC4 {
  static constexpr double support = 2.0;
  static constexpr double sigma() {
    if constexpr (D == 1)
      return 3.0 / 4.0;
    else if constexpr (D == 2)
      return 9.0 / (4.0 * std::numbers::pi);
    else
      return 495.0 / (256.0 * std::numbers::pi);
  }
  static constexpr double f(double q) {
    if (q >= 2.0)
      return 0.0;
    const double s = 0.5 * q;
    const double t = 1.0 - s;
    const double t2 = t * t;
    if constexpr (D == 1)
      return t2 * t2 * t * (1.0 + 5.0 * s + 8.0 * s * s);
    else
      return t2 * t2 * t2 * (1.0 + 6.0 * s + 35.0 / 3.0 * s * s);
  }
  static constexpr double df(double q) {
    if (q >= 2.0)
      return 0.0;
    const double s = 0.5 * q;
    const double t = 1.0 - s;
    const double t2 = t * t;
    // d/ds of the polynomials, simplified: 1D -> -14 s (1 + 4 s) t^4 ; 3D -> -56/3 s (1 + 5 s) t^5
    if constexpr (D == 1)
      return 0.5 * (-14.0 * s * (1.0 + 4.0 * s) * t2 * t2);
    else
      return 0.5 * (-56.0 / 3.0 * s * (1.0 + 5.0 * s) * t2 * t2 * t);
  }
};

} // namespace shard::kernel
