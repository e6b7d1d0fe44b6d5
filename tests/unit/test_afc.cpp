// The AFC concrete model (seed 002) against its formulas: the pressure path of uniaxial-strain
// compression past mu_lock and back (three zones, unloading and reloading), the triaxial
// stress difference at yield on the surface of eqs. 5-6 with the Willam-Warnke Lode factor,
// the damage of eq. 9 along prescribed paths, and the tension limit. Ashcrete constants from
// inputs/materials/ashcrete.toml (seed 002 Table 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "shard/config/deck.hpp"
#include "shard/core/particle_store.hpp"
#include "shard/material/eos/afc_pressure.hpp"
#include "shard/material/solid_response.hpp"
#include "shard/material/strength/afc_strength.hpp"

using namespace shard;
using material::SymmetricTensor;

namespace {

// The library's Ashcrete in a one-body deck.
config::Material ashcrete() {
  std::ifstream in(std::string(SHARD_SOURCE_DIR) + "/inputs/materials/ashcrete.toml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string deck = "[run]\ntitle = \"afc\"\ngeometry = \"1d\"\nend_time = 1e-6\n" +
                           text.str() +
                           "\n[[body]]\nmaterial = \"ashcrete\"\nspacing = 1e-3\n"
                           "shape = { type = \"segment\", min = [0.0], max = [0.01] }\n";
  return config::parse_deck(deck, "ashcrete.toml").materials.front();
}

// Table 1 in SI, restated for the hand formulas.
constexpr double Pc = 60.6e6, mc = 0.00683811, ml = 0.13814;
constexpr double K1 = 6429.9e6, K2 = -47138.6e6, K3 = 255724.2e6, Tmax = 4.378e6;
constexpr double C1 = 125.85e6, C2 = 102.0e6, C3 = 0.012089, C4 = 1.0, C11 = -0.000627;
constexpr double An = 0.00754125e-6, Plock = 640.46e6, D1 = 0.000311742e-6;

double cubic(double mu) {
  return K1 * mu + K2 * mu * mu + K3 * mu * mu * mu;
}
const double Ke = Pc / mc;
constexpr double Klock = 37.0e9; // assumed in the library file (Table 1 has none)
const double PL = cubic(ml);

// Eq. 5 on the compression meridian, D = 0, quasi-static.
double surface_compression(double P) {
  const double I1 = -std::min(P, Plock);
  return C1 - C2 * std::exp(An * I1) - C4 * I1;
}

} // namespace

TEST(AfcPressure, TheTableGapsAsShardReadsThem) {
  // The numbers behind the theory manual's notes on Table 1: the cubic's slope at mu_lock would
  // make the locked solid softer than the porous elastic concrete, so the deck must give k_lock.
  EXPECT_NEAR(K1 + 2.0 * K2 * ml + 3.0 * K3 * ml * ml, 8.0465e9, 1e6);
  EXPECT_NEAR(Ke, 8.862e9, 1e6);
  EXPECT_EQ(std::get<material::AfcEosParameters>(ashcrete().eos.model).k_lock, Klock);
  EXPECT_NEAR(PL, 662.8e6, 0.1e6);
  EXPECT_NEAR(cubic(mc), 41.85e6, 0.01e6);
}

TEST(AfcPressure, UniaxialCompressionPastLockAndBack) {
  const auto m = ashcrete();
  const material::AfcPressure eos(m.density, std::get<material::AfcEosParameters>(m.eos.model));
  double mu_max = 0.0;
  const auto at = [&](double mu) {
    mu_max = std::max(mu_max, mu);
    return eos.pressure(mu, mu_max);
  };
  // Loading: elastic, crushing (the plateau at P_crush, then the cubic), locked.
  for (int k = 0; k <= 200; ++k) {
    const double mu = 0.2 * k / 200.0;
    const double expected = mu <= mc   ? Ke * mu
                            : mu <= ml ? std::max(Pc, cubic(mu))
                                       : PL + Klock * (mu - ml);
    ASSERT_NEAR(at(mu), expected, 1e-9 * std::abs(expected) + 1.0) << "loading mu = " << mu;
  }
  // Unloading from mu_max = 0.2 (locked) is linear with k_lock, down to the tension limit.
  for (int k = 0; k <= 100; ++k) {
    const double mu = 0.2 - 0.25 * k / 100.0;
    const double expected = std::max(PL + Klock * (0.2 - ml) - Klock * (0.2 - mu), -Tmax);
    ASSERT_NEAR(at(mu), expected, 1e-9 * std::abs(expected) + 1.0) << "unloading mu = " << mu;
  }
  // Reloading retraces the line back to mu_max, then the locked branch continues.
  EXPECT_NEAR(at(0.15), PL + Klock * (0.15 - ml), 1.0);
  EXPECT_NEAR(at(0.21), PL + Klock * (0.21 - ml), 1.0);
}

TEST(AfcPressure, UnloadAndReloadInTheCrushingZone) {
  // From mu_max = 0.07 the modulus lies between Ke and k_lock in proportion to
  // (mu_max - mu_crush) / (mu_lock - mu_crush).
  const auto m = ashcrete();
  const material::AfcPressure eos(m.density, std::get<material::AfcEosParameters>(m.eos.model));
  const double mu_max = 0.07;
  const double Ku = Ke + (Klock - Ke) * (mu_max - mc) / (ml - mc);
  EXPECT_NEAR(eos.unloading_modulus(mu_max), Ku, 1.0);
  for (const double mu : {0.069, 0.065, 0.06, 0.05, 0.07}) {
    // (at 0.05 the line has reached the tension limit)
    const double expected = std::max(cubic(mu_max) - Ku * (mu_max - mu), -Tmax);
    EXPECT_NEAR(eos.pressure(mu, mu_max), expected, 1.0) << mu;
  }
  // The permanent compaction after unloading to zero pressure.
  EXPECT_NEAR(eos.plastic_volumetric_strain(mu_max), mu_max - cubic(mu_max) / Ku, 1e-15);
  EXPECT_EQ(eos.plastic_volumetric_strain(0.5 * mc), 0.0);
}

TEST(AfcPressure, TensionNeverBelowMinusTmax) {
  const auto m = ashcrete();
  const material::AfcPressure eos(m.density, std::get<material::AfcEosParameters>(m.eos.model));
  for (const double mu_max : {0.0, 0.003, 0.05, 0.2})
    for (int k = 0; k <= 100; ++k) {
      const double mu = mu_max - 0.3 * k / 100.0;
      EXPECT_GE(eos.pressure(mu, mu_max), -Tmax) << mu_max << " " << mu;
    }
  EXPECT_DOUBLE_EQ(eos.pressure(-0.01, 0.0), -Tmax);
}

TEST(WillamWarnke, MeridiansAndConvexRange) {
  for (const double psi : {0.5, 0.6, 0.7, 0.85, 1.0}) {
    EXPECT_NEAR(material::willam_warnke(std::numbers::pi / 3.0, psi), 1.0, 1e-12) << psi;
    EXPECT_NEAR(material::willam_warnke(0.0, psi), psi, 1e-12) << psi;
    // Monotonic between the meridians.
    double last = 0.0;
    for (int k = 0; k <= 60; ++k) {
      const double r = material::willam_warnke(std::numbers::pi / 3.0 * k / 60.0, psi);
      EXPECT_GE(r, last - 1e-12);
      last = r;
    }
  }
  // Lode angle of triaxial compression (axial most compressive: J3 < 0) and extension.
  SymmetricTensor compression, extension;
  compression[SymmetricTensor::xx] = -2.0;
  compression[SymmetricTensor::yy] = compression[SymmetricTensor::zz] = 1.0;
  extension[SymmetricTensor::xx] = 2.0;
  extension[SymmetricTensor::yy] = extension[SymmetricTensor::zz] = -1.0;
  EXPECT_NEAR(material::lode_cos_3theta(compression), -1.0, 1e-12);
  EXPECT_NEAR(material::lode_cos_3theta(extension), 1.0, 1e-12);
}

TEST(AfcStrength, TriaxialYieldLiesOnTheSurface) {
  // A triaxial test at confining pressure s_c: sigma = diag(-s_c - q, -s_c, -s_c), so
  // P = s_c + q/3. At yield q solves q = sigma_max(P(q)); the radial return of a trial state
  // with twice that q must land on it (criterion 1%), on the compression meridian (R = 1) and,
  // for triaxial extension, on psi times the compression value.
  const auto m = ashcrete();
  const material::SolidResponse solid({m});
  const double psi = std::get<material::AfcStrengthParameters>(m.strength.model).extension_ratio;
  for (const double confining : {0.0, 10e6, 50e6, 100e6, 300e6, 800e6}) {
    double q = C1 - C2; // fixed point of q = f(s_c + q/3)
    for (int it = 0; it < 200; ++it)
      q = surface_compression(confining + q / 3.0);
    for (const bool extension_test : {false, true}) {
      // Extension at the same pressure P: the deviator reversed (J3 > 0).
      const double P = confining + q / 3.0;
      const double q_expected = extension_test ? psi * q : q;
      core::ParticleStore s(1);
      s.enable_solid();
      s.enable_compaction();
      s.resize_real(1);
      s.material[0] = 0;
      s.rho[0] = m.density;
      s.u[0] = 0.0;
      s.p[0] = P;
      s.damage[0] = 0.0;
      s.compaction[0] = 0.0;
      s.strain_rate[0] = 0.0;
      s.plastic_strain[0] = 0.0;
      const double sign = extension_test ? -1.0 : 1.0, trial = 2.0 * q_expected;
      s.stress_deviator = {
          -sign * 2.0 * trial / 3.0, sign * trial / 3.0, sign * trial / 3.0, 0.0, 0.0, 0.0};
      solid.plastic_return(s, false, 0.0);
      const double q_after = SymmetricTensor::load(s.stress_deviator.data()).von_mises();
      EXPECT_NEAR(q_after / q_expected, 1.0, 0.01)
          << "confining " << confining << (extension_test ? " extension" : " compression");
    }
  }
}

TEST(AfcStrength, TensionSurfaceRateFactorAndDamage) {
  const auto m = ashcrete();
  const material::AfcStrength afc(m.strength.shear_modulus,
                                  std::get<material::AfcStrengthParameters>(m.strength.model));
  material::StrengthState st;
  st.pressure = 0.0;
  EXPECT_NEAR(afc.yield_stress(st), C1 - C2, 1e-6);
  st.pressure = -0.5 * Tmax; // eq. 6: half-way to the tensile limit
  EXPECT_NEAR(afc.yield_stress(st), 0.5 * (C1 - C2), 1e-6);
  st.pressure = -Tmax;
  EXPECT_NEAR(afc.yield_stress(st), 0.0, 1e-6);
  st.pressure = 50e6; // damaged: (C2 + (C1 - C2) D) in eq. 5
  st.damage = 0.5;
  EXPECT_NEAR(afc.yield_stress(st), C1 - (C2 + (C1 - C2) * 0.5) * std::exp(-An * 50e6) + C4 * 50e6,
              1e-6);
  st.damage = 1.0;
  st.pressure = 0.0;
  EXPECT_EQ(afc.yield_stress(st), 0.0);
  // Huh-Kang at 1e3 1/s: 1 + C3 ln 1e3 + C11 ln^2 1e3.
  st.damage = 0.0;
  st.pressure = 50e6;
  st.strain_rate = 1e3;
  const double L = std::log(1e3);
  EXPECT_NEAR(afc.yield_stress(st), surface_compression(50e6) * (1.0 + C3 * L + C11 * L * L), 1e-6);
  // Beyond p_lock the surface is flat.
  st.strain_rate = 0.0;
  st.pressure = 2.0 * Plock;
  EXPECT_NEAR(afc.yield_stress(st), surface_compression(Plock), 1e-6);
}

TEST(AfcDamage, Equation9AlongPrescribedPaths) {
  const auto m = ashcrete();
  const material::AfcStrength afc(m.strength.shear_modulus,
                                  std::get<material::AfcStrengthParameters>(m.strength.model));
  material::StrengthState st;
  // (a) Shear at P = 100 MPa: D = sum dep / (P D1) = 100 x 1e-4 / 0.0311742.
  double D = 0.0, mu_max = 0.0;
  st.pressure = 100e6;
  for (int k = 0; k < 100; ++k)
    afc.commit_history({D, mu_max}, st, m.density, 1e-4);
  EXPECT_NEAR(D, 0.01 / (100e6 * D1), 1e-12);
  // (b) At P = 10 MPa, -I1 D1 = 0.0031 is floored at 0.01: D = 50 x 1e-4 / 0.01 = 0.5.
  D = 0.0;
  st.pressure = 10e6;
  for (int k = 0; k < 50; ++k)
    afc.commit_history({D, mu_max}, st, m.density, 1e-4);
  EXPECT_NEAR(D, 0.5, 1e-12);
  // (c) Compaction without shear from 0 to mu = 0.05: D = mu_p(0.05) / (1.5 mu_lock), with
  // mu_p = mu - P(mu) / K_u(mu); then capped at 1.
  D = 0.0;
  mu_max = 0.0;
  st.pressure = 0.0;
  for (int k = 1; k <= 100; ++k)
    afc.commit_history({D, mu_max}, st, m.density * (1.0 + 0.05 * k / 100.0), 0.0);
  const double Ku = Ke + (Klock - Ke) * (0.05 - mc) / (ml - mc);
  EXPECT_NEAR(mu_max, 0.05, 1e-12);
  EXPECT_NEAR(D, (0.05 - cubic(0.05) / Ku) / (1.5 * ml), 1e-9);
  for (int k = 0; k < 100; ++k)
    afc.commit_history({D, mu_max}, st, m.density, 1.0);
  EXPECT_EQ(D, 1.0);
}

// Crushed concrete keeps the friction of eq. 5 at D = 1 (C1 - C1 exp(An I1) - C4 I1 under
// pressure): a fully damaged AFC particle still follows Hooke's law and returns onto that
// residual surface, while a fully damaged elastic-plastic one carries no deviator.
TEST(AfcStrength, FullyDamagedConcreteShearsOnItsResidualSurface) {
  config::Material steel;
  steel.strength.model = material::ElasticPlasticParameters{.yield_stress = 1e9};
  steel.strength.shear_modulus = 80e9;
  const material::SolidResponse solid({ashcrete(), steel});
  core::ParticleStore s(3);
  s.enable_solid();
  s.resize_real(2);
  std::vector<double> L(18, 0.0);
  for (std::size_t i = 0; i < 2; ++i) {
    s.material[i] = static_cast<double>(i);
    s.rho[i] = 2000.0;
    s.u[i] = 0.0;
    s.p[i] = 50e6;
    s.damage[i] = 1.0;
    s.plastic_strain[i] = 0.0;
    for (std::size_t k = 0; k < 6; ++k)
      s.stress_deviator[i * 6 + k] = 0.0;
    L[i * 9 + 1] = 1e3; // simple shear dv_x/dy = 1e3 1/s
  }
  solid.stress_rate(s, L);
  const double G = ashcrete().strength.shear_modulus;
  // Hooke: dS_xy/dt = 2 G (1e3 / 2) from a zero deviator; nothing for the failed steel.
  EXPECT_NEAR(s.dS_dt[3], G * 1e3, 1e-6 * G * 1e3);
  EXPECT_EQ(s.dS_dt[6 + 3], 0.0);
  // A shear far beyond the surface returns onto eq. 5 at D = 1, P = 50 MPa, quasi-static, with
  // the Lode factor of pure shear (theta = pi / 6).
  s.stress_deviator[3] = 1e9;
  s.strain_rate[0] = 0.0;
  solid.plastic_return(s, false, 0.0);
  const material::AfcStrength afc(
      G, std::get<material::AfcStrengthParameters>(ashcrete().strength.model));
  material::StrengthState st;
  st.pressure = 50e6;
  st.damage = 1.0;
  st.cos_3theta = 0.0; // pure shear
  const double residual = afc.yield_stress(st);
  EXPECT_NEAR(
      residual,
      (C1 - C1 * std::exp(-An * 50e6) + C4 * 50e6) *
          material::willam_warnke(
              std::numbers::pi / 6.0,
              std::get<material::AfcStrengthParameters>(ashcrete().strength.model).extension_ratio),
      1e-3 * residual);
  EXPECT_GT(residual, 10e6);
  EXPECT_NEAR(SymmetricTensor::load(&s.stress_deviator[0]).von_mises(), residual, 1e-9 * residual);
}
