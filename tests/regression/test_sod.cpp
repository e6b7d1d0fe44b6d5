// Sod shock tube against the exact Riemann solution: post-shock plateaus of pressure and
// velocity within 2%, shock position within 2 smoothing lengths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "shard/analysis/exact_riemann.hpp"
#include "verification_support.hpp"

using namespace shard;

TEST(Sod, PlateausAndShockPositionMatchTheExactSolution) {
  const auto cfg = verification::verification_deck("sod");
  const auto run = verification::run(cfg);
  const double t = run.summary.time;
  ASSERT_NEAR(t, 0.2, 1e-12);
  const analysis::ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);

  // Star region, left of the contact (after the rarefaction tail) and right of it (before the
  // shock), each shrunk by a few smoothing lengths from its edges.
  const double tail = exact.left_tail_speed() * t, contact = exact.u_star() * t;
  const double shock = exact.right_head_speed() * t;
  for (auto [lo, hi] :
       {std::pair{tail + 0.03, contact - 0.03}, std::pair{contact + 0.03, shock - 0.03}}) {
    const double p = verification::mean_in(run, run.p, lo, hi);
    const double u = verification::mean_in(run, run.vr, lo, hi);
    std::printf("[measured] sod: star region [%.3f, %.3f): p %.5f (exact %.5f, %+.2f%%), "
                "u %.5f (exact %.5f, %+.2f%%)\n",
                lo, hi, p, exact.p_star(), 100 * (p / exact.p_star() - 1), u, exact.u_star(),
                100 * (u / exact.u_star() - 1));
    // The plateau criterion; measured (2026-12) p +0.08% and +0.23%, u +0.76% and +0.65%.
    EXPECT_NEAR(p / exact.p_star(), 1.0, 0.02) << "[" << lo << ", " << hi << ")";
    EXPECT_NEAR(u / exact.u_star(), 1.0, 0.02) << "[" << lo << ", " << hi << ")";
  }

  // Shock: the outermost particle whose pressure is above the mean of p* and p_R.
  const double p_mid = 0.5 * (exact.p_star() + 0.1);
  double x_shock = -1.0, h_shock = 0.0;
  for (std::size_t i = 0; i < run.r.size(); ++i)
    if (run.p[i] > p_mid && run.r[i] > x_shock) {
      x_shock = run.r[i];
      h_shock = run.h[i];
    }
  std::printf("[measured] sod: shock at %.4f, exact %.4f, difference %.2f h\n", x_shock, shock,
              std::abs(x_shock - shock) / h_shock);
  // The shock criterion; measured 0.14 h (2026-12).
  EXPECT_LT(std::abs(x_shock - shock), 2.0 * h_shock)
      << "shock at " << x_shock << ", exact " << shock << ", h " << h_shock;
}
