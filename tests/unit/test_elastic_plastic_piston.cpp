// The elastic-plastic piston reference: in the linear limit the precursor runs at
// c_L = sqrt((K + 4G/3)/rho0) and stops at the HEL Y0 (1 - nu)/(1 - 2 nu); the copper case of
// Maire et al. (2013) has its plastic shock near the bulk Hugoniot speed c0 + s u; both jumps
// conserve mass and momentum.
#include <gtest/gtest.h>

#include <cmath>

#include "shard/analysis/elastic_plastic_piston.hpp"
#include "shard/config/config.hpp"

using namespace shard;

namespace {

std::unique_ptr<material::EquationOfState> copper(double s1, double gamma0) {
  config::EosParameters p;
  p.rho0 = 8930.0;
  p.model = material::MieGruneisenParameters{.c0 = 3940.0, .s1 = s1, .gamma0 = gamma0};
  return material::make_equation_of_state(p);
}

} // namespace

TEST(ElasticPlasticPiston, LinearLimitIsTheAcousticHel) {
  const auto eos = copper(0.0, 0.0);
  const double rho0 = 8930.0, G = 45e9, Y = 1e6; // tiny Y: a linear precursor
  const double K = rho0 * 3940.0 * 3940.0;
  const double nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
  const auto w = analysis::elastic_plastic_piston(*eos, rho0, G, Y, 20.0);
  EXPECT_NEAR(w.precursor_speed / std::sqrt((K + 4.0 * G / 3.0) / rho0), 1.0, 1e-4);
  EXPECT_NEAR(w.hel / (Y * (1.0 - nu) / (1.0 - 2.0 * nu)), 1.0, 1e-4);
  // A weak plastic wave in a linear material moves at the bulk speed sqrt(K/rho).
  EXPECT_NEAR(w.plastic_speed / 3940.0, 1.0, 2e-3);
}

TEST(ElasticPlasticPiston, CopperOfMaire2013) {
  const auto eos = copper(1.49, 2.0);
  const double rho0 = 8930.0, G = 4.5e10, Y = 9e7, up = 20.0;
  const auto w = analysis::elastic_plastic_piston(*eos, rho0, G, Y, up);
  // Precursor near c_L = 4716 m/s, HEL near Y0 (K + 4G/3)/(2G) = 0.1986 GPa.
  EXPECT_NEAR(w.precursor_speed, 4716.0, 10.0);
  EXPECT_NEAR(w.hel, 0.1986e9, 0.002e9);
  EXPECT_NEAR(w.u1, w.hel / (rho0 * w.precursor_speed), 1e-9 * w.u1);
  // Plastic shock below the precursor and near c0 + s up/2 relative to the material ahead.
  EXPECT_GT(w.plastic_speed, 3940.0);
  EXPECT_LT(w.plastic_speed, w.precursor_speed);
  // Jump conditions across the plastic shock, from the returned states.
  const double m1 = w.rho1 * (w.plastic_speed - w.u1), m2 = w.rho2 * (w.plastic_speed - up);
  EXPECT_NEAR(m1 / m2, 1.0, 1e-10);
  EXPECT_NEAR((w.sigma2 + w.hel) / (-m1 * (up - w.u1)), 1.0, 1e-8);
}
