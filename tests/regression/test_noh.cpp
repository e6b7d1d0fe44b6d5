// Noh implosion (planar, cylindrical and spherical): the post-shock density plateau within 5% of
// rho0 ((gamma+1)/(gamma-1))^d = 4, 16, 64, away from the wall-heating zone near the origin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "verification_support.hpp"

using namespace shard;

namespace {

void check_noh(const config::Config& cfg, const std::string& deck, int dim, double lo, double hi) {
  const auto run = verification::run(cfg);
  const double t = run.summary.time;
  const double plateau = std::pow(4.0, dim);
  const double shock = t / 3.0;
  ASSERT_LT(hi, shock);
  const double rho = verification::mean_in(run, run.rho, lo, hi);
  std::printf("[measured] %s: mean density in [%g, %g) = %.4f, plateau %g, error %+.2f%%\n",
              deck.c_str(), lo, hi, rho, plateau, 100.0 * (rho / plateau - 1.0));
  // The plateau criterion; measured -1.08%, -4.48% and, at a 64^3 octant, -3.84% (2026-12).
  EXPECT_NEAR(rho / plateau, 1.0, 0.05)
      << deck << ": mean density " << rho << " in [" << lo << ", " << hi << ")";
}

} // namespace

TEST(Noh, Planar) {
  check_noh(verification::verification_deck("noh_1d"), "noh_1d", 1, 0.05, 0.17);
}
TEST(Noh, Cylindrical) {
  check_noh(verification::verification_deck("noh_2d"), "noh_2d", 2, 0.07, 0.17);
}
// The spherical case converges slowly (the wall-heated centre pushes the shock out): at the 40^3
// octant CI affords the plateau is 9% low, at a 64^3 octant within the 5% criterion. CI checks
// the inflow at 40^3; tools/validate runs the plateau criterion at 64^3.
TEST(Noh, SphericalInflowIsNotPreheated) {
  // At t = 0.3 the shock is at r = 0.1 and the body's outer edge at 0.55: the inflow between
  // (clear of the shock's and the edge's kernel supports) is [0.15, 0.45).
  auto cfg = verification::verification_deck("noh_3d");
  cfg.run.end_time = 0.3;
  const auto run = verification::run(cfg);
  const double t = run.summary.time;
  // Ahead of the shock the gas is compressed without a shock: rho = (1 + t/r)^2 and u stays at
  // its adiabat, 1e-6 (rho/rho0)^(2/3) < 1e-5 J/kg. A viscosity that acts on the smooth inflow
  // heats it; the criterion is 0.1% of the post-shock 1/2 v^2 = 0.5 J/kg, on the means over
  // shells 0.025 thick. (Single particles on the coordinate axes, where two symmetry planes
  // meet, run up to 13% dense and twice as hot: the cubic lattice's imprint.)
  constexpr int shells = 12;
  constexpr double lo = 0.15, width = 0.025;
  double u_sum[shells] = {}, rho_sum[shells] = {}, exact_sum[shells] = {};
  int count[shells] = {};
  for (std::size_t i = 0; i < run.r.size(); ++i) {
    const int k = static_cast<int>(std::floor((run.r[i] - lo) / width));
    if (k < 0 || k >= shells)
      continue;
    u_sum[k] += run.p[i] / ((5.0 / 3.0 - 1.0) * run.rho[i]);
    rho_sum[k] += run.rho[i];
    exact_sum[k] += (1.0 + t / run.r[i]) * (1.0 + t / run.r[i]);
    ++count[k];
  }
  double u_max = 0.0, rho_error = 0.0;
  for (int k = 0; k < shells; ++k) {
    ASSERT_GT(count[k], 0);
    u_max = std::max(u_max, u_sum[k] / count[k]);
    rho_error = std::max(rho_error, std::abs(rho_sum[k] / exact_sum[k] - 1.0));
  }
  std::printf("[measured] noh_3d inflow in [0.15, 0.45) at t = 0.3, shell means: largest u "
              "%.3e J/kg (post-shock 0.5), largest density error %.2f%%\n",
              u_max, 100.0 * rho_error);
  // The criteria; measured 3.0e-4 J/kg and 0.85% (2026-12).
  EXPECT_LT(u_max, 5e-4);
  EXPECT_LT(rho_error, 0.02);
}

TEST(NohValidation, Spherical) {
  auto cfg = verification::verification_deck("noh_3d");
  cfg.bodies[0].spacing = 0.85 / 64.0;
  check_noh(cfg, "noh_3d at a 64^3 octant", 3, 0.09, 0.17);
}
