// Sedov-Taylor blast in 2D and 3D: the shock radius (half-height of the shell-averaged density
// front) within 3% of the self-similar solution, and total energy conserved to 1e-3.
#include <gtest/gtest.h>

#include <cstdio>

#include "shard/analysis/sedov_taylor.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

void check_sedov(const std::string& deck, int dim, double blast_energy) {
  const auto cfg = verification::verification_deck(deck);
  const auto run = verification::run(cfg);
  const analysis::SedovTaylor sedov(5.0 / 3.0, dim);
  const double R = sedov.shock_radius(blast_energy, 1.0, run.summary.time);
  const double dx = cfg.bodies.front().spacing;
  const double R_sph = verification::shock_radius_half_height(run, dx, 1.0);
  std::printf("[measured] %s: shock radius %.4f, exact %.4f (xi0 %.5f), error %+.2f%%, "
              "energy error %.2e, %lld steps\n",
              deck.c_str(), R_sph, R, sedov.xi0(), 100.0 * (R_sph / R - 1.0),
              run.summary.energy_error, static_cast<long long>(run.summary.steps));
  // The criteria; measured +0.83% and +2.07%, 3.8e-4 and 5.7e-4 in 2D and 3D (2026-12).
  EXPECT_NEAR(R_sph / R, 1.0, 0.03) << deck << ": SPH shock at " << R_sph << ", exact " << R;
  EXPECT_LT(run.summary.energy_error, 1e-3) << deck;
}

} // namespace

TEST(Sedov, Cylindrical2D) {
  check_sedov("sedov_2d", 2, 1.0);
}
TEST(Sedov, Spherical3D) {
  check_sedov("sedov_3d", 3, 1.0);
}
