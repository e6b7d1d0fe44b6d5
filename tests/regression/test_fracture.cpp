// Fracture verification: the Grady-Kipp rate dependence of the fracture stress in a bar pulled
// at constant strain rate (slope 3/(m+3)), no tension in fully damaged particles, and a spall
// plane where the release waves of a symmetric plate impact first cross.
#include <gtest/gtest.h>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "shard/material/damage/damage_model.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

// The largest principal stress (tension positive) of real particle i.
double tension(const core::ParticleStore& s, std::size_t i) {
  return material::largest_principal_value(material::cauchy_stress(s, i));
}

// The peak over time of the mean sigma_xx (tension positive) of the bar's middle third, at the
// strain rate `rate`; the largest tension carried by a fully damaged particle goes to
// `damaged_tension`.
double fracture_stress(double rate, double& damaged_tension) {
  auto cfg = verification::verification_deck("grady_kipp_bar");
  cfg.bodies[0].expansion->rate = rate;
  cfg.boundaries[0].velocity[0] = -rate * 3e-3;
  cfg.boundaries[1].velocity[0] = rate * 3e-3;
  // The stress rises at M eps_dot (M = rho c_L^2 = 2.7e11 Pa); at 5e3 1/s it peaks near
  // 65 ns, and the time to fracture falls as eps_dot^(-m/(m+3)).
  cfg.run.end_time = 2.5e-7 * std::pow(5e3 / rate, 1.0 / 3.0);
  double peak = 0.0;
  verification::run_observed(cfg, [&](const core::ParticleStore& s, double) {
    double sum = 0.0, n = 0.0;
    for (std::size_t i = 0; i < s.n_real(); ++i) {
      if (s.x[i] > 2e-3 && s.x[i] < 4e-3) {
        sum += s.stress_deviator[i * 6] - s.p[i];
        n += 1.0;
      }
      if (s.damage[i] >= 1.0)
        damaged_tension = std::max(damaged_tension, tension(s, i));
    }
    peak = std::max(peak, n > 0.0 ? sum / n : 0.0);
  });
  return peak;
}

} // namespace

TEST(GradyKippBar, FractureStressGrowsWithStrainRateAsTheTheoryPredicts) {
  // Least-squares slope of log sigma_f over log eps_dot for two decades of rate; Grady-Kipp:
  // 3 / (m + 3) = 2/3 for m = 1.5. Criterion: within 10%.
  const std::vector<double> rates{5e3, 5e4, 5e5};
  std::vector<double> lx, ly;
  double damaged_tension = -std::numeric_limits<double>::infinity();
  for (const double rate : rates) {
    const double sigma_f = fracture_stress(rate, damaged_tension);
    std::printf("[measured] Grady-Kipp bar: eps_dot = %.0e 1/s, fracture stress %.4e Pa\n", rate,
                sigma_f);
    lx.push_back(std::log(rate));
    ly.push_back(std::log(sigma_f));
  }
  const double mx = (lx[0] + lx[1] + lx[2]) / 3.0, my = (ly[0] + ly[1] + ly[2]) / 3.0;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    sxy += (lx[k] - mx) * (ly[k] - my);
    sxx += (lx[k] - mx) * (lx[k] - mx);
  }
  const double slope = sxy / sxx, expected = 3.0 / (1.5 + 3.0);
  std::printf("[measured] Grady-Kipp bar: slope %.4f, theory %.4f (%+.1f%%)\n", slope, expected,
              100.0 * (slope / expected - 1.0));
  EXPECT_NEAR(slope / expected, 1.0, 0.10);
  // A fully damaged particle carries no tension.
  std::printf("[measured] largest tension in a fully damaged particle: %.3e Pa\n", damaged_tension);
  EXPECT_LE(damaged_tension, 0.0);
}

TEST(Spall1D, SpallPlaneFormsWhereTheReleaseWavesCross) {
  // Flyer 2 mm, target 6 mm, elastic steel: the releases cross at x = 6 - 2 = 4 mm at
  // t = (a + b) / c_L. The first particle to start damaging and the first to be fully damaged
  // (where the target separates) must lie within 2 h of that plane. The onset time is reported:
  // the SPH free surfaces and the impact start delay the waves by O(h / c_L) each.
  const auto cfg = verification::verification_deck("spall_1d");
  const double h = cfg.sph.h_over_dx * cfg.bodies[1].spacing;
  double onset_x = 0.0, onset_t = -1.0, full_x = 0.0, full_t = -1.0;
  double damaged_tension = -std::numeric_limits<double>::infinity();
  verification::run_observed(cfg, [&](const core::ParticleStore& s, double t) {
    for (std::size_t i = 0; i < s.n_real(); ++i) {
      if (onset_t < 0.0 && s.damage[i] > 0.0) {
        onset_t = t;
        onset_x = s.x[i];
      }
      if (full_t < 0.0 && s.damage[i] >= 1.0) {
        full_t = t;
        full_x = s.x[i];
      }
      if (s.damage[i] >= 1.0)
        damaged_tension = std::max(damaged_tension, tension(s, i));
    }
  });
  const double c_L = std::sqrt((7850.0 * 4570.0 * 4570.0 + 4.0 * 80e9 / 3.0) / 7850.0);
  std::printf("[measured] spall: onset at x = %.4f mm, t = %.4f us; first full damage at "
              "x = %.4f mm, t = %.4f us (releases cross at 4 mm, %.4f us; h = %.3f mm)\n",
              onset_x * 1e3, onset_t * 1e6, full_x * 1e3, full_t * 1e6, 8e-3 / c_L * 1e6, h * 1e3);
  ASSERT_GT(full_t, 0.0) << "the target did not spall";
  EXPECT_NEAR(onset_x, 4e-3, 2.0 * h);
  EXPECT_NEAR(full_x, 4e-3, 2.0 * h);
  EXPECT_GT(onset_t, 8e-3 / c_L); // no damage before the releases meet
  EXPECT_LE(damaged_tension, 0.0);
}
