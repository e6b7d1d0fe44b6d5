// Sedov-Taylor blast in 2D and 3D: the shock radius (peak of the shell-averaged density) within
// 3% of the self-similar solution, and total energy conserved to 1e-3.
#include <gtest/gtest.h>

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
  const double R_sph = verification::peak_density_radius(run, dx);
  EXPECT_NEAR(R_sph / R, 1.0, 0.03) << deck << ": SPH shock at " << R_sph << ", exact " << R;
  EXPECT_LT(run.summary.energy_error, 1e-3) << deck;
}

} // namespace

TEST(Sedov, Cylindrical2D) { check_sedov("sedov_2d", 2, 1.0); }
TEST(Sedov, Spherical3D) { check_sedov("sedov_3d", 3, 1.0); }
