// Elastic-plastic piston (copper, Maire et al. 2013): the slab at -20 m/s hits a reflecting
// wall (the piston frame). The elastic precursor and the plastic shock must be where the jump
// conditions put them (analysis::elastic_plastic_piston), within 2 smoothing lengths, and the
// stress on the precursor plateau must be the HEL Y0 (1 - nu)/(1 - 2 nu) within 3%. Energy
// (kinetic + internal, which holds the plastic work) is conserved to the time integration error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "shard/analysis/elastic_plastic_piston.hpp"
#include "verification_support.hpp"

using namespace shard;

TEST(ElasticPlasticPiston, CopperFrontsAndHel) {
  auto cfg = verification::verification_deck("elastic_plastic_piston");
  const auto& mat = cfg.materials[0];
  const double rho0 = mat.density, G = mat.strength.shear_modulus,
               Y = std::get<material::ElasticPlasticParameters>(mat.strength.model).yield_stress;
  const double up = -cfg.bodies[0].velocity[0];
  const auto eos = material::make_equation_of_state(mat.eos);
  const auto ref = analysis::elastic_plastic_piston(*eos, rho0, G, Y, up);
  const double K = rho0 * std::get<material::MieGruneisenParameters>(mat.eos.model).c0 *
                   std::get<material::MieGruneisenParameters>(mat.eos.model).c0;
  const double nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
  const double hel = Y * (1.0 - nu) / (1.0 - 2.0 * nu);

  const auto run = verification::run(cfg);
  const double t = run.summary.time;
  // In the wall frame the undisturbed material moves at -up: fronts at (speed - up) t.
  const double x_elastic = (ref.precursor_speed - up) * t;
  const double x_plastic = (ref.plastic_speed - up) * t;
  const double v1 = ref.u1 - up; // wall-frame velocity between the fronts
  const double e_measured = verification::front_position(run, run.vr, 0.5 * (-up + v1));
  const double p_measured = verification::front_position(run, run.vr, 0.5 * v1);
  const double h = cfg.sph.h_over_dx * cfg.bodies[0].spacing;
  // The plateau: the middle fifth between the measured fronts (both are smeared over ~10 h).
  const double mid = 0.5 * (e_measured + p_measured), gap = e_measured - p_measured;
  const double plateau =
      -verification::mean_in(run, run.sigma_xx, mid - 0.1 * gap, mid + 0.1 * gap);
  std::printf("[measured] elastic_plastic_piston: precursor at %.4f m (theory %.4f, %+.2f h), "
              "plastic shock at %.4f m (theory %.4f, %+.2f h)\n",
              e_measured, x_elastic, (e_measured - x_elastic) / h, p_measured, x_plastic,
              (p_measured - x_plastic) / h);
  std::printf("[measured] elastic_plastic_piston: HEL plateau %.4f GPa, Y0 (1-nu)/(1-2nu) = "
              "%.4f GPa (%+.2f%%), jump-condition HEL %.4f GPa; energy error %.2e\n",
              1e-9 * plateau, 1e-9 * hel, 100.0 * (plateau / hel - 1.0), 1e-9 * ref.hel,
              run.summary.energy_error);
  // The criteria; measured +1.24 h, -1.49 h and +0.46% (2026-12).
  EXPECT_NEAR(e_measured, x_elastic, 2.0 * h);
  EXPECT_NEAR(p_measured, x_plastic, 2.0 * h);
  EXPECT_NEAR(plateau / hel, 1.0, 0.03);
  EXPECT_LT(run.summary.energy_error, 2e-4); // measured 1.2e-5 (2026-12); 10x
}
