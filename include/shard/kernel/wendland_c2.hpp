#pragma once
// Wendland C2 kernel, support 2h (Wendland 1995, Adv. Comput. Math. 4, 389; normalisation of
// Dehnen & Aly 2012, MNRAS 425, 1068), with s = q/2:
//   1D: f = (1 - s)^3 (1 + 3 s),  sigma_1 = 5/8
//   2D, 3D: f = (1 - s)^4 (1 + 4 s),  sigma_2 = 7/(4 pi),  sigma_3 = 21/(16 pi)
#include <numbers>

namespace shard::kernel {

template <int D> struct WendlandC2 {
  static constexpr double support = 2.0;
  static constexpr double sigma() {
    if constexpr (D == 1)
      return 5.0 / 8.0;
    else if constexpr (D == 2)
      return 7.0 / (4.0 * std::numbers::pi);
    else
      return 21.0 / (16.0 * std::numbers::pi);
  }
  static constexpr double f(double q) {
    if (q >= 2.0)
      return 0.0;
    const double s = 0.5 * q;
    const double t = 1.0 - s;
    if constexpr (D == 1)
      return t * t * t * (1.0 + 3.0 * s);
    else
      return t * t * t * t * (1.0 + 4.0 * s);
  }
  static constexpr double df(double q) {
    if (q >= 2.0)
      return 0.0;
    const double s = 0.5 * q;
    const double t = 1.0 - s;
    // d/dq = 1/2 d/ds
    if constexpr (D == 1)
      return 0.5 * (-12.0 * s * t * t);
    else
      return 0.5 * (-20.0 * s * t * t * t);
  }
};

} // namespace shard::kernel
