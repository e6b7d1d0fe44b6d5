// Kernels: normalisation and gradient consistency by numerical quadrature, in 1, 2 and 3D.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "shard/kernel/kernel.hpp"

using namespace shard::kernel;

namespace {

// Composite Simpson's rule for int_0^R f(r) dr.
template <class F> double simpson(F&& f, double R) {
  const int n = 20000;
  const double dr = R / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += w * f(k * dr);
  }
  return s * dr / 3.0;
}

// Surface of the unit sphere in d dimensions: S_1 = 2, S_2 = 2 pi, S_3 = 4 pi.
constexpr double unit_surface(int d) {
  return d == 1 ? 2.0 : (d == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi);
}

// Integral of W over R^d by the radial quadrature int_0^{2h} W(r) S_d r^{d-1} dr.
template <class K> double integral_of_w(double h) {
  constexpr int d = K::dim;
  return simpson([&](double r) { return K::w(r, h) * unit_surface(d) * std::pow(r, d - 1); },
                 K::support * h);
}

// Gradient consistency: int x_a dW/dx_b dV = -delta_ab, radially -S_d/d int r^d dW/dr dr = 1.
template <class K> double gradient_moment(double h) {
  constexpr int d = K::dim;
  return -unit_surface(d) / d *
         simpson([&](double r) { return K::dw_dr(r, h) * std::pow(r, d); }, K::support * h);
}

// Derivative against a central difference of W.
template <class K> double max_derivative_error(double h) {
  double worst = 0.0;
  for (double q = 0.05; q < 1.95; q += 0.05) {
    const double r = q * h, e = 1e-6 * h;
    const double fd = (K::w(r + e, h) - K::w(r - e, h)) / (2 * e);
    worst = std::max(worst, std::abs(fd - K::dw_dr(r, h)) / (K::w(0.0, h) / h));
  }
  return worst;
}

template <class K> void check_kernel() {
  for (double h : {0.1, 1.0, 3.7}) {
    EXPECT_NEAR(integral_of_w<K>(h), 1.0, 1e-6) << "h = " << h;
    EXPECT_NEAR(gradient_moment<K>(h), 1.0, 1e-6) << "h = " << h;
    EXPECT_LT(max_derivative_error<K>(h), 1e-6);
    // Compact support: zero at (to round-off) and beyond 2h.
    EXPECT_LT(std::abs(K::w(K::support * h, h)), 1e-12 * K::w(0.0, h));
    EXPECT_EQ(K::w(K::support * h * 1.01, h), 0.0);
    EXPECT_EQ(K::dw_dr(K::support * h * 1.01, h), 0.0);
  }
}

} // namespace

TEST(Kernels, CubicSpline1D) {
  check_kernel<Kernel<CubicSpline<1>, 1>>();
}
TEST(Kernels, CubicSpline2D) {
  check_kernel<Kernel<CubicSpline<2>, 2>>();
}
TEST(Kernels, CubicSpline3D) {
  check_kernel<Kernel<CubicSpline<3>, 3>>();
}
TEST(Kernels, WendlandC2_1D) {
  check_kernel<Kernel<WendlandC2<1>, 1>>();
}
TEST(Kernels, WendlandC2_2D) {
  check_kernel<Kernel<WendlandC2<2>, 2>>();
}
TEST(Kernels, WendlandC2_3D) {
  check_kernel<Kernel<WendlandC2<3>, 3>>();
}
TEST(Kernels, WendlandC4_1D) {
  check_kernel<Kernel<WendlandC4<1>, 1>>();
}
TEST(Kernels, WendlandC4_2D) {
  check_kernel<Kernel<WendlandC4<2>, 2>>();
}
TEST(Kernels, WendlandC4_3D) {
  check_kernel<Kernel<WendlandC4<3>, 3>>();
}

TEST(Kernels, CubicSplineHandValues) {
  // f(0) = 1, f(1) = 1/4, f(1.5) = 1/32; 3D sigma = 1/pi.
  using K = Kernel<CubicSpline<3>, 3>;
  EXPECT_DOUBLE_EQ(K::w(0.0, 1.0), 1.0 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(K::w(1.0, 1.0), 0.25 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(K::w(1.5, 1.0), 0.25 * 0.125 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(K::dw_dr(1.0, 1.0), -0.75 / std::numbers::pi);
}
