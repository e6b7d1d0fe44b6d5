// Noh implosion (planar, cylindrical and spherical): the post-shock density plateau within 5% of
// rho0 ((gamma+1)/(gamma-1))^d = 4, 16, 64, away from the wall-heating zone near the origin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "verification_support.hpp"

using namespace shard;

namespace {

void check_noh(const std::string& deck, int dim, double lo, double hi) {
  const auto run = verification::run(verification::verification_deck(deck));
  const double t = run.summary.time;
  const double plateau = std::pow(4.0, dim);
  const double shock = t / 3.0;
  ASSERT_LT(hi, shock);
  const double rho = verification::mean_in(run, run.rho, lo, hi);
  std::printf("[measured] %s: mean density in [%g, %g) = %.4f, plateau %g, error %+.2f%%\n",
              deck.c_str(), lo, hi, rho, plateau, 100.0 * (rho / plateau - 1.0));
  EXPECT_NEAR(rho / plateau, 1.0, 0.05)
      << deck << ": mean density " << rho << " in [" << lo << ", " << hi << ")";
}

} // namespace

TEST(Noh, Planar) {
  check_noh("noh_1d", 1, 0.05, 0.17);
}
TEST(Noh, Cylindrical) {
  check_noh("noh_2d", 2, 0.07, 0.17);
}
// At the resolution CI affords (a 40^3 octant) the spherical plateau is still ~20% low: the
// spherical case runs in tools/validate, not in CI, until it converges within 5% there.
TEST(NohValidation, Spherical) {
  check_noh("noh_3d", 3, 0.09, 0.17);
}
