// Elastic wave (1D, uniaxial strain): a copper slab at 1 m/s hits a reflecting wall and an
// elastic wave runs into it at c_L = sqrt((K + 4G/3)/rho0) relative to the material (the lab
// front speed is c_L - v). The speed is measured between two times so that the start-up at the
// wall and the width of the front cancel: within 1% of c_L. Behind the front the stress is
// sigma_xx = -rho0 c_L v (within 2%), and the total energy (kinetic, internal and elastic, all
// in u) is conserved to the time integration error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "verification_support.hpp"

using namespace shard;

TEST(ElasticWave, LongitudinalSpeed) {
  constexpr double rho0 = 8930.0, c0 = 3940.0, G = 45.0e9, v = 1.0;
  const double K = rho0 * c0 * c0;
  const double cl = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  const double sigma = -rho0 * cl * v;

  auto cfg = verification::verification_deck("elastic_wave_1d");
  const double t2 = cfg.run.end_time;
  const auto late = verification::run(cfg);
  cfg.run.end_time = 0.5 * t2;
  const auto early = verification::run(cfg);
  const double x1 = verification::front_position(early, early.vr, -0.5 * v);
  const double x2 = verification::front_position(late, late.vr, -0.5 * v);
  const double speed = (x2 - x1) / (t2 - early.summary.time) + v;
  const double s_behind = verification::mean_in(late, late.sigma_xx, 0.2 * x2, 0.8 * x2);
  std::printf("[measured] elastic_wave_1d: front at %.4g mm and %.4g mm, wave speed %.1f m/s, "
              "c_L = %.1f m/s, error %+.3f%%\n",
              1e3 * x1, 1e3 * x2, speed, cl, 100.0 * (speed / cl - 1.0));
  std::printf("[measured] elastic_wave_1d: sigma_xx behind %.4g MPa, -rho0 c_L v = %.4g MPa, "
              "error %+.2f%%; energy error %.2e\n",
              1e-6 * s_behind, 1e-6 * sigma, 100.0 * (s_behind / sigma - 1.0),
              late.summary.energy_error);
  // The criteria, and 10x the measured errors (2026-12): speed -0.033%, stress -2.0e-6.
  EXPECT_NEAR(speed / cl, 1.0, 0.01);
  EXPECT_NEAR(speed / cl, 1.0, 3e-3);
  EXPECT_NEAR(s_behind / sigma, 1.0, 0.02);
  EXPECT_NEAR(s_behind / sigma, 1.0, 2e-5);
  // The fronts at (c_L - v) t, but for the start-up at the wall: measured -0.06 h and -0.10 h
  // (2026-12); 10x.
  const double h = cfg.sph.h_over_dx * cfg.bodies[0].spacing;
  EXPECT_NEAR(x1, (cl - v) * early.summary.time, h);
  EXPECT_NEAR(x2, (cl - v) * t2, h);
  EXPECT_LT(late.summary.energy_error, 3e-4); // measured 2.0e-5 (2026-12); 10x
}
