// Piston-driven shock in copper (us-up EOS, hydrodynamic): a slab at up = 500 m/s hits a
// reflecting wall. In the wall frame the shock moves at Us - up, with Us = c0 + s up, and leaves
// p = rho0 Us up behind it. The speed is measured between two times, so that the start-up
// transient at the wall and the width of the front cancel; both within 2% of the Hugoniot.
#include <gtest/gtest.h>

#include <cstdio>

#include "verification_support.hpp"

using namespace shard;

namespace {

constexpr double rho0 = 8930.0, c0 = 3940.0, s = 1.49, up = 500.0;

} // namespace

TEST(PistonShock, CopperUsUp) {
  const double us = c0 + s * up;
  const double rho_h = rho0 * us / (us - up);
  const double p_h = rho0 * us * up;
  const double mid = 0.5 * (rho0 + rho_h);

  auto cfg = verification::verification_deck("piston_copper");
  const double t2 = cfg.run.end_time;
  const auto late = verification::run(cfg);
  cfg.run.end_time = 0.5 * t2;
  const auto early = verification::run(cfg);
  const double t1 = early.summary.time, x1 = verification::front_position(early, early.rho, mid);
  const double x2 = verification::front_position(late, late.rho, mid);
  ASSERT_DOUBLE_EQ(late.summary.time, t2);

  const double h = cfg.sph.h_over_dx * cfg.bodies[0].spacing; // initial smoothing length
  const double speed = (x2 - x1) / (t2 - t1);
  const double p = verification::mean_in(late, late.p, 0.3 * x2, 0.8 * x2);
  std::printf("[measured] piston_copper: shock at %.4g mm (t = %.3g us) and %.4g mm (t = %.3g "
              "us), %.0f h travelled\n",
              1e3 * x1, 1e6 * t1, 1e3 * x2, 1e6 * t2, x2 / h);
  std::printf("[measured] piston_copper: shock speed %.1f m/s, Hugoniot Us - up = %.1f m/s, "
              "error %+.2f%%\n",
              speed, us - up, 100.0 * (speed / (us - up) - 1.0));
  std::printf("[measured] piston_copper: plateau pressure %.4g GPa, rho0 Us up = %.4g GPa, "
              "error %+.2f%%\n",
              1e-9 * p, 1e-9 * p_h, 100.0 * (p / p_h - 1.0));
  // The criteria, and 10x the measured errors (2026-12): speed -0.026%, pressure -3.6e-6.
  EXPECT_NEAR(speed / (us - up), 1.0, 0.02);
  EXPECT_NEAR(speed / (us - up), 1.0, 3e-3);
  EXPECT_NEAR(p / p_h, 1.0, 0.02);
  EXPECT_NEAR(p / p_h, 1.0, 5e-5);
  // The shock at (Us - up) t but for the start-up at the wall: measured +0.06 h and +0.03 h
  // (2026-12); 10x.
  EXPECT_NEAR(x1, (us - up) * t1, h);
  EXPECT_NEAR(x2, (us - up) * t2, h);
}
