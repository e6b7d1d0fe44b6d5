// Single-particle tests of the damage laws against hand-integrated values: Grady-Kipp growth
// through successive flaw activations and the flaw limiter, the crack dimension, Cagnoux-Glenn
// onset and growth over the Glenn-Chudnovsky size (which solves its energy balance) gated by the
// intact material's stress, the intact stress itself, the
// Johnson-Cook failure strain and its sum, and the coupling of damage back to the stress.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "shard/core/particle_store.hpp"
#include "shard/material/damage/cagnoux_glenn_damage.hpp"
#include "shard/material/damage/damage_models.hpp"
#include "shard/material/damage/damage_response.hpp"
#include "shard/material/damage/grady_kipp_damage.hpp"
#include "shard/material/damage/johnson_cook_failure.hpp"
#include "shard/material/solid_response.hpp"

using namespace shard;
using material::SymmetricTensor;

namespace {

constexpr double rho = 7800.0, G = 80e9, K = 160e9;

// One particle in uniform hydrostatic tension sigma (p = -sigma, S = 0), with the longitudinal
// sound speed of (K, G).
core::ParticleStore one_particle(double sigma, int max_flaws, bool cagnoux_glenn) {
  core::ParticleStore s(3);
  s.enable_solid();
  s.enable_flaws(max_flaws);
  if (cagnoux_glenn)
    s.enable_fracture_onset();
  s.resize_real(1);
  s.rho[0] = rho;
  s.cs[0] = std::sqrt((K + 4.0 * G / 3.0) / rho);
  s.p[0] = -sigma;
  s.h[0] = 1e-3;
  s.active[0] = 1.0;
  s.material[0] = 0;
  s.damage[0] = 0.0;
  for (int k = 0; k < 6; ++k)
    s.stress_deviator[static_cast<std::size_t>(k)] = 0.0;
  return s;
}

double young() {
  return 9.0 * K * G / (3.0 * K + G);
}

material::DamageStep step_of(double dt, double support) {
  material::DamageStep st;
  st.dt = dt;
  st.support_radius = support;
  st.shear_modulus = G;
  st.damage_factor = 0.5;
  return st;
}

config::DamageParameters grady_kipp(int d, bool limiter) {
  config::DamageParameters p;
  p.crack_dimension = d;
  p.model = material::GradyKippParameters{.max_flaws = 3, .flaw_limiter = limiter};
  return p;
}

material::GradyKippDamage grady_kipp_model(const config::DamageParameters& p) {
  return {p, std::get<material::GradyKippParameters>(p.model)};
}

material::CagnouxGlennDamage cagnoux_glenn_model(const config::DamageParameters& p) {
  return {p, std::get<material::CagnouxGlennParameters>(p.model)};
}

// Cagnoux-Glenn with K_IC = 50 MPa m^(1/2), and one particle of threshold 1 GPa in hydrostatic
// tension sigma.
material::CagnouxGlennDamage cagnoux_glenn_50() {
  config::DamageParameters p;
  p.model = material::CagnouxGlennParameters{.fracture_toughness = 50e6};
  return cagnoux_glenn_model(p);
}
core::ParticleStore cagnoux_glenn_particle(double sigma) {
  auto s = one_particle(sigma, 0, true);
  s.fracture_threshold[0] = 1e9;
  return s;
}

// Advance holding the intact tension at sigma (the store's p = -(1 - D) sigma, as after the
// equation of state) until fully damaged; returns the time of the steps taken.
double time_to_failure_at(const material::DamageModel& model, core::ParticleStore& s,
                          const material::DamageStep& st, double sigma) {
  double t = 0.0;
  while (s.damage[0] < 1.0) {
    s.p[0] = -sigma * (1.0 - s.damage[0]);
    model.advance(s, 0, st);
    t += st.dt;
  }
  return t;
}

// Advance with a fixed stress until fully damaged; returns the time taken.
double time_to_failure(const material::DamageModel& model, core::ParticleStore& s, double dt,
                       double support) {
  double t = 0.0;
  for (int n = 0; n < 10000000 && s.damage[0] < 1.0; ++n) {
    model.advance(s, 0, step_of(dt, support));
    t += dt;
  }
  return t;
}

} // namespace

TEST(GradyKippDamage, GrowsThroughSuccessiveActivations) {
  // Flaws at 1, 2, 3 x 1e-4 and a fixed tension with sigma / E = 1.5e-4: one flaw is active
  // until (1 - D) drops to 0.75 (the strain sigma / ((1 - D) E) reaches 2e-4), two until 0.5,
  // then three. With rate r_n = n^(1/3) c_g / R_s for D^(1/3), the time to D = 1 is
  //   0.25^(1/3) / r_1 + (0.5^(1/3) - 0.25^(1/3)) / r_2 + (1 - 0.5^(1/3)) / r_3.
  const double E = young();
  auto s = one_particle(1.5e-4 * E, 3, false);
  s.flaw_strain = {1e-4, 2e-4, 3e-4};
  s.flaw_count[0] = 3.0;
  const auto model = grady_kipp_model(grady_kipp(3, false));
  const double support = 2e-3, cg = 0.4 * s.cs[0];
  const double r1 = cg / support, r2 = std::cbrt(2.0) * r1, r3 = std::cbrt(3.0) * r1;
  const double expected =
      std::cbrt(0.25) / r1 + (std::cbrt(0.5) - std::cbrt(0.25)) / r2 + (1.0 - std::cbrt(0.5)) / r3;
  const double t = time_to_failure(model, s, expected / 20000.0, support);
  EXPECT_NEAR(t / expected, 1.0, 2e-4);
  EXPECT_DOUBLE_EQ(s.damage[0], 1.0);
  EXPECT_DOUBLE_EQ(s.active_flaws[0], 3.0);
}

TEST(GradyKippDamage, ConstantRateIsExactInDToTheOneOverD) {
  // All flaws active from the start: D^(1/d) = n^(1/d) c_g t / R_s exactly, for d = 1, 2, 3.
  for (const int d : {1, 2, 3}) {
    const double E = young();
    auto s = one_particle(5e-4 * E, 3, false);
    s.flaw_strain = {1e-4, 2e-4, 3e-4};
    s.flaw_count[0] = 3.0;
    const auto model = grady_kipp_model(grady_kipp(d, true));
    const double support = 2e-3, dt = 1e-9;
    const double rate = std::pow(3.0, 1.0 / d) * 0.4 * s.cs[0] / support;
    for (int n = 0; n < 50; ++n)
      model.advance(s, 0, step_of(dt, support));
    EXPECT_NEAR(s.damage[0], std::pow(rate * 50 * dt, d), 1e-12) << "d = " << d;
  }
}

TEST(GradyKippDamage, FlawLimiterCapsDamageByActiveFraction) {
  // One of three flaws active, at a strain that stays below the second even at D = 1/3:
  // the limiter holds D at n_a / n_t = 1/3.
  const double E = young();
  auto s = one_particle(1.2e-4 * E, 3, false);
  s.flaw_strain = {1e-4, 2e-4, 3e-4};
  s.flaw_count[0] = 3.0;
  const auto model = grady_kipp_model(grady_kipp(3, true));
  for (int n = 0; n < 100000; ++n)
    model.advance(s, 0, step_of(1e-8, 2e-3));
  EXPECT_DOUBLE_EQ(s.damage[0], 1.0 / 3.0);
}

TEST(GradyKippDamage, NoGrowthInCompressionOrWithoutFlaws) {
  auto s = one_particle(-1e9, 3, false); // compression
  s.flaw_strain = {1e-6, 2e-6, 3e-6};
  s.flaw_count[0] = 3.0;
  const auto model = grady_kipp_model(grady_kipp(3, true));
  EXPECT_EQ(model.advance(s, 0, step_of(1e-8, 2e-3)), std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.damage[0], 0.0);
  auto flawless = one_particle(1e9, 3, false);
  flawless.flaw_count[0] = 0.0;
  model.advance(flawless, 0, step_of(1e-8, 2e-3));
  EXPECT_EQ(flawless.damage[0], 0.0);
}

TEST(GradyKippDamage, StrainIsThatOfTheIntactMaterial) {
  // D = 0.5, tension p = -b (the coupling has halved the intact -2b) and an elastic deviator
  // S = diag(2a, -a, -a) with a = b = 0.5e-4 E. The intact stress has sigma_1 = 2a + 2b, a strain
  // of 2e-4: one of the flaws at 1.5, 2.5 and 3.5 x 1e-4 is active. Dividing the whole stress by
  // (1 - D) would give 3e-4 and two. With the scaled shear modulus, S is the intact one times
  // (1 - D): sigma_1 = 4a + 2b, 3e-4, two flaws.
  const double E = young(), a = 0.5e-4 * E, b = 0.5e-4 * E;
  for (const bool scaled : {false, true}) {
    auto s = one_particle(b, 3, false);
    s.damage[0] = 0.5;
    s.stress_deviator[SymmetricTensor::xx] = 2.0 * a;
    s.stress_deviator[SymmetricTensor::yy] = -a;
    s.stress_deviator[SymmetricTensor::zz] = -a;
    s.flaw_strain = {1.5e-4, 2.5e-4, 3.5e-4};
    s.flaw_count[0] = 3.0;
    auto p = grady_kipp(3, false);
    p.scale_shear_modulus = scaled;
    const auto model = grady_kipp_model(p);
    model.advance(s, 0, step_of(0.0, 2e-3));
    EXPECT_EQ(s.active_flaws[0], scaled ? 2.0 : 1.0) << "scaled shear modulus: " << scaled;
  }
}

TEST(GradyKippDamage, TimeStepLimitBoundsTheGrowthPerStep) {
  const double E = young();
  auto s = one_particle(5e-4 * E, 3, false);
  s.flaw_strain = {1e-4, 2e-4, 3e-4};
  s.flaw_count[0] = 3.0;
  const auto model = grady_kipp_model(grady_kipp(3, true));
  const double support = 2e-3;
  const double rate = std::cbrt(3.0) * 0.4 * s.cs[0] / support;
  // From D = 0: dt <= 0.5 (0 + 0.1) / rate.
  EXPECT_NEAR(model.advance(s, 0, step_of(0.0, support)), 0.05 / rate, 1e-12 / rate);
}

TEST(GlennChudnovsky, SizeSolvesTheEnergyBalanceAndHasBothLimits) {
  // The fragment size solves 24 K^2 = rho E e^2 s^3 + 12 sigma^2 s (G_c / s = rho e^2 s^2 / 24
  // + sigma^2 / (2E) with G_c = K^2 / E).
  const double sigma = 1e9, Kic = 50e6, E = 200e9;
  for (const double rate : {1e2, 1e4, 1e6, 1e8}) {
    const double s = material::glenn_chudnovsky_size(sigma, Kic, rho, E, rate);
    const double lhs = 24.0 * Kic * Kic;
    const double rhs = rho * E * rate * rate * s * s * s + 12.0 * sigma * sigma * s;
    EXPECT_NEAR(rhs / lhs, 1.0, 1e-10) << "rate " << rate;
  }
  // Low rate: 2 K^2 / sigma^2; high rate: Grady's (24 K^2 / (rho c e)^2)^(1/3), c^2 = E / rho.
  EXPECT_NEAR(material::glenn_chudnovsky_size(sigma, Kic, rho, E, 1e-3) / (2 * Kic * Kic / 1e18),
              1.0, 1e-9);
  EXPECT_DOUBLE_EQ(material::glenn_chudnovsky_size(sigma, Kic, rho, E, 0.0), 2 * Kic * Kic / 1e18);
  const double rate = 1e12, c = std::sqrt(E / rho);
  EXPECT_NEAR(material::glenn_chudnovsky_size(sigma, Kic, rho, E, rate) /
                  std::cbrt(24.0 * Kic * Kic / std::pow(rho * c * rate, 2)),
              1.0, 1e-3);
}

TEST(CagnouxGlennDamage, OnsetAtTheThresholdThenGrowthAtTheCrackSpeed) {
  const auto model = cagnoux_glenn_50();
  auto s = cagnoux_glenn_particle(0.9e9);
  auto st = step_of(1e-9, 2e-3);
  st.tensile_strain_rate = 1e4;
  model.advance(s, 0, st);
  EXPECT_EQ(s.fragment_size[0], 0.0); // below the threshold: no onset
  EXPECT_EQ(s.damage[0], 0.0);
  s.p[0] = -1.05e9;
  model.advance(s, 0, st);
  const double size =
      material::glenn_chudnovsky_size(1e9, 50e6, rho, young(), st.tensile_strain_rate);
  EXPECT_DOUBLE_EQ(s.fragment_size[0], size);
  // D^(1/3) = 2 v t / s from the onset step on, at Freund's speed v = 0.4 c_L (1 - 1 / 1.05);
  // full damage at t = s / (2 v).
  const double cg = 0.4 * s.cs[0] * (1.0 - 1.0 / 1.05);
  EXPECT_NEAR(std::cbrt(s.damage[0]), 2.0 * cg * st.dt / size, 1e-12);
  const double t = st.dt + time_to_failure_at(model, s, st, 1.05e9);
  EXPECT_NEAR(t, size / (2.0 * cg), st.dt);
}

TEST(CagnouxGlennDamage, CracksRunAtFreundsSpeedAcrossTheSmallerOfFragmentAndParticle) {
  // v = c_g (1 - sigma_c / sigma_1): zero at the threshold, half the terminal speed at twice it.
  EXPECT_EQ(material::freund_crack_speed(2000.0, 1e9, 1e9), 0.0);
  EXPECT_EQ(material::freund_crack_speed(2000.0, 1e9, 0.5e9), 0.0);
  EXPECT_DOUBLE_EQ(material::freund_crack_speed(2000.0, 1e9, 2e9), 1000.0);
  EXPECT_DOUBLE_EQ(material::crack_growth_length(2e-3, 0.25e-3), 0.125e-3);
  EXPECT_DOUBLE_EQ(material::crack_growth_length(0.1e-3, 0.25e-3), 0.05e-3);
  EXPECT_DOUBLE_EQ(material::crack_growth_length(2e-3, 0.0), 1e-3);
  // A particle of spacing 0.1 mm at twice its threshold: its fragment size (2 K_IC^2 /
  // sigma_c^2 = 5 mm at a low rate) is larger, so D^(1/3) grows at v / (0.05 mm) and the
  // particle fails after 0.05 mm / v, v = 0.4 c_L / 2.
  const auto model = cagnoux_glenn_50();
  auto s = cagnoux_glenn_particle(2e9);
  auto st = step_of(1e-10, 2e-3);
  st.particle_size = 0.1e-3;
  const double v = 0.2 * s.cs[0];
  model.advance(s, 0, st);
  EXPECT_GT(s.fragment_size[0], st.particle_size);
  EXPECT_NEAR(std::cbrt(s.damage[0]), v * st.dt / 0.05e-3, 1e-12);
  const double t = st.dt + time_to_failure_at(model, s, st, 2e9);
  EXPECT_NEAR(t, 0.05e-3 / v, st.dt);
}

TEST(CagnouxGlennDamage, GrowthStopsWhileTheIntactStressIsBelowTheThreshold) {
  // Onset at 1.05 sigma_c; then the tension of the intact material falls to 0.9 sigma_c (a
  // neighbouring crack's relief): D stays; back at 1.05 sigma_c it grows at the same rate.
  const auto model = cagnoux_glenn_50();
  auto s = cagnoux_glenn_particle(1.05e9);
  auto st = step_of(1e-9, 2e-3);
  st.tensile_strain_rate = 1e4;
  for (int n = 0; n < 3; ++n)
    model.advance(s, 0, st);
  const double D = s.damage[0];
  const double rate = std::cbrt(D) / (3.0 * st.dt); // D^(1/3) grows linearly from the onset
  ASSERT_GT(D, 0.0);
  s.p[0] = -0.9e9 * (1.0 - D); // the reduced tension the store holds for 0.9 sigma_c intact
  EXPECT_EQ(model.advance(s, 0, st), std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.damage[0], D);
  s.p[0] = -1.05e9 * (1.0 - D);
  model.advance(s, 0, st);
  EXPECT_NEAR(std::cbrt(s.damage[0]), std::cbrt(D) + rate * st.dt, 1e-12);
}

TEST(IntactStress, UndoesTheTensionReductionAndTheScaledShearModulus) {
  // D = 0.5, the store's p = -0.5 GPa (the reduced tension of -1 GPa intact), S = diag(0.2,
  // -0.1, -0.1) GPa: the intact sigma_xx = 0.2 + 1 GPa with a constant G, 0.4 + 1 GPa with
  // G (1 - D) (the deviator then is half the intact one). Compression is not reduced.
  auto s = one_particle(0.5e9, 0, false);
  s.damage[0] = 0.5;
  s.stress_deviator[0] = 0.2e9;
  s.stress_deviator[1] = s.stress_deviator[2] = -0.1e9;
  const auto constant = material::intact_stress(s, 0, false);
  EXPECT_DOUBLE_EQ(constant[0], 1.2e9);
  EXPECT_DOUBLE_EQ(constant[1], 0.9e9);
  EXPECT_DOUBLE_EQ(material::largest_principal_value(constant), 1.2e9);
  EXPECT_DOUBLE_EQ(material::intact_stress(s, 0, true)[0], 1.4e9);
  s.p[0] = 1e9;
  EXPECT_DOUBLE_EQ(material::intact_stress(s, 0, false)[0], -0.8e9);
}

TEST(JohnsonCookFailure, FailureStrainOf4340Steel) {
  // Seed 002 Table 2: D1..D5 = 0.05, 3.44, -2.12, 0.002, 0.61.
  config::JohnsonCookFailureParameters p{0.05, 3.44, -2.12, 0.002, 0.61, 0.002};
  // Uniaxial tension (sigma* = 1/3), quasi-static, room temperature:
  // 0.05 + 3.44 exp(-2.12/3) = 1.746903...
  EXPECT_NEAR(material::johnson_cook_failure_strain(p, 1.0 / 3.0, 0.001, 0.0),
              0.05 + 3.44 * std::exp(-2.12 / 3.0), 1e-14);
  EXPECT_NEAR(material::johnson_cook_failure_strain(p, 1.0 / 3.0, 0.001, 0.0), 1.746903, 1e-6);
  // Compression raises eps_f (sigma* = -1 is not clamped to 0): 0.05 + 3.44 e^2.12.
  EXPECT_NEAR(material::johnson_cook_failure_strain(p, -1.0, 0.001, 0.0),
              0.05 + 3.44 * std::exp(2.12), 1e-12);
  // Rate and temperature: eps_dot* = 1e3 / 0.002 = 5e5, T* = 0.5.
  EXPECT_NEAR(material::johnson_cook_failure_strain(p, 0.0, 1e3, 0.5),
              3.49 * (1.0 + 0.002 * std::log(5e5)) * (1.0 + 0.305), 1e-12);
}

TEST(JohnsonCookFailure, DamageIsTheSumOfPlasticStrainOverFailureStrain) {
  config::JohnsonCookFailureParameters p{0.05, 3.44, -2.12, 0.0, 0.0, 1.0};
  material::StrengthParameters strength;
  strength.model = material::ElasticPlasticParameters{};
  const material::JohnsonCookFailure model(p, strength);
  // Uniaxial tension 300 MPa: S_xx = 200 MPa, S_yy = S_zz = -100 MPa, p = -100 MPa.
  auto s = one_particle(100e6, 0, false);
  s.stress_deviator[0] = 200e6;
  s.stress_deviator[1] = s.stress_deviator[2] = -100e6;
  s.plastic_strain_rate[0] = 1e3;
  s.strain_rate[0] = 1e3;
  const double eps_f = 0.05 + 3.44 * std::exp(-2.12 / 3.0);
  const double dt = 1e-6; // 1e-3 plastic strain per step
  for (int n = 0; n < 500; ++n)
    model.advance(s, 0, step_of(dt, 2e-3));
  EXPECT_NEAR(s.damage[0], 0.5 / eps_f, 1e-12);
  for (int n = 0; n < 5000; ++n)
    model.advance(s, 0, step_of(dt, 2e-3));
  EXPECT_DOUBLE_EQ(s.damage[0], 1.0);
}

// Johnson-Cook failure is a failure indicator: a particle halfway to failure carries its full
// tension and flows at its full yield stress; at D = 1 it fails as any other. A crack model at
// the same D has half of both.
TEST(DamageCoupling, JohnsonCookFailureLeavesTheParticleIntactUntilItFails) {
  const auto material_with = [](bool johnson_cook) {
    config::Material m;
    m.strength.model = material::ElasticPlasticParameters{.yield_stress = 1e9};
    m.strength.shear_modulus = G;
    if (johnson_cook) {
      m.damage.model = material::JohnsonCookFailureParameters{0.05, 3.44, -2.12, 0.0, 0.0, 1.0};
    } else {
      m.damage = grady_kipp(3, false);
    }
    return m;
  };
  for (const bool jc : {true, false}) {
    config::Config cfg;
    cfg.materials.push_back(material_with(jc));
    const material::DamageResponse response(cfg, 2.0);
    const material::SolidResponse solid(cfg.materials);
    auto s = one_particle(1e9, 3, false);
    s.damage[0] = 0.5;
    response.reduce_tension(s);
    EXPECT_DOUBLE_EQ(s.p[0], jc ? -1e9 : -0.5e9);
    // A deviator at twice the yield stress (von Mises 2 GPa) returns to Y = 1 GPa intact, to
    // 0.5 GPa at half coupled damage.
    s.stress_deviator[0] = 4e9 / 3.0;
    s.stress_deviator[1] = s.stress_deviator[2] = -2e9 / 3.0;
    s.plastic_strain[0] = 0.0;
    s.strain_rate[0] = 0.0;
    s.u[0] = 0.0;
    solid.plastic_return(s, false, 0.0);
    const double von_mises = material::SymmetricTensor::load(&s.stress_deviator[0]).von_mises();
    EXPECT_NEAR(von_mises, jc ? 1e9 : 0.5e9, 1e-3);
    // Failed: no tension.
    s.damage[0] = 1.0;
    s.p[0] = -1e9;
    response.reduce_tension(s);
    EXPECT_DOUBLE_EQ(s.p[0], 0.0);
  }
  EXPECT_EQ(material::coupled_damage(true, 0.999), 0.0);
  EXPECT_EQ(material::coupled_damage(true, 1.0), 1.0);
  EXPECT_EQ(material::coupled_damage(false, 0.3), 0.3);
}

TEST(DamageCoupling, TensionScalesAndFullDamageRelievesTheDeviator) {
  config::Config cfg;
  config::Material m;
  m.strength.model = material::ElasticParameters{};
  m.strength.shear_modulus = G;
  m.damage = grady_kipp(3, true);
  cfg.materials.push_back(m);
  const material::DamageResponse response(cfg, 2.0);
  auto s = one_particle(1e9, 3, false);
  s.damage[0] = 0.25;
  response.reduce_tension(s);
  EXPECT_DOUBLE_EQ(s.p[0], -0.75e9);
  s.p[0] = 2e9; // compression is untouched
  response.reduce_tension(s);
  EXPECT_DOUBLE_EQ(s.p[0], 2e9);
  // Fully damaged: the deviator goes to zero at the next advance, tension too.
  s.damage[0] = 1.0;
  s.p[0] = -1e8;
  s.stress_deviator[0] = 5e8;
  s.flaw_count[0] = 0.0;
  response.advance(s, std::vector<double>(9, 0.0), 1e-9);
  EXPECT_EQ(s.stress_deviator[0], 0.0);
  EXPECT_EQ(s.p[0], 0.0);
}

TEST(DamageCoupling, YieldFallsLinearlyAndShearModulusMayScale) {
  config::Material m;
  m.strength.model = material::ElasticPlasticParameters{.yield_stress = 1e9};
  m.strength.shear_modulus = G;
  m.damage = grady_kipp(3, true);
  m.damage.scale_shear_modulus = true;
  const auto model = material::make_strength_model(m.strength);
  material::StrengthState st;
  st.damage = 0.4;
  EXPECT_DOUBLE_EQ(model->yield_stress(st), 0.6e9);
  material::StrengthParameters elastic;
  elastic.model = material::ElasticParameters{};
  elastic.shear_modulus = G;
  st.damage = 1.0;
  EXPECT_EQ(material::make_strength_model(elastic)->yield_stress(st), 0.0); // not NaN
  // dS/dt = 2 G (1 - D) dev(e) for a pure shear rate with "scaled".
  const material::SolidResponse solid({m});
  auto s = one_particle(0.0, 3, false);
  s.damage[0] = 0.5;
  std::vector<double> L(9, 0.0);
  L[1] = L[3] = 1e3; // dv_x/dy = dv_y/dx: e_xy = 1e3
  solid.stress_rate(s, L);
  EXPECT_DOUBLE_EQ(s.dS_dt[SymmetricTensor::xy], 2.0 * G * 0.5 * 1e3);
}

TEST(DamageSeparation, SmoothingLengthShrinksToEightTenths) {
  config::Config cfg;
  config::Material m;
  m.strength.model = material::ElasticParameters{};
  m.strength.shear_modulus = G;
  m.damage = grady_kipp(3, true);
  m.damage.separation = config::Separation::smoothing_length;
  cfg.materials.push_back(m);
  const material::DamageResponse response(cfg, 2.0);
  auto s = one_particle(0.0, 3, false);
  EXPECT_DOUBLE_EQ(response.smoothing_length_factor(s, 0), 1.0);
  s.damage[0] = 0.5;
  EXPECT_DOUBLE_EQ(response.smoothing_length_factor(s, 0), 0.9);
  s.damage[0] = 1.0;
  EXPECT_DOUBLE_EQ(response.smoothing_length_factor(s, 0), 0.8);
  EXPECT_FALSE(response.uses_sum_exclusion());
}

// Each damage model registers the per-particle state it keeps; the store itself names no model.
// A later material with more flaws widens the population, and the particle record grows with it.
TEST(DamageFields, EachModelRegistersItsOwnState) {
  core::ParticleStore s(3);
  s.enable_solid();
  const std::size_t solid_record = s.record_doubles();
  const auto registered = [&](const char* name) { return s.find(name) != nullptr; };
  material::DamageParameters none, jc, cg, gk5, gk12;
  jc.model = material::JohnsonCookFailureParameters{};
  cg.model = material::CagnouxGlennParameters{};
  material::GradyKippParameters g;
  g.max_flaws = 5;
  gk5.model = g;
  g.max_flaws = 12;
  gk12.model = g;
  material::add_damage_fields(s, none);
  material::add_damage_fields(s, jc);
  EXPECT_EQ(s.record_doubles(), solid_record);
  EXPECT_FALSE(registered("flaw_strain") || registered("fracture_threshold"));
  material::add_damage_fields(s, gk5);
  EXPECT_EQ(s.max_flaws(), 5);
  EXPECT_EQ(s.record_doubles(), solid_record + 5 + 2);
  material::add_damage_fields(s, cg);
  EXPECT_TRUE(registered("fracture_threshold") && registered("fragment_size"));
  material::add_damage_fields(s, gk12);
  material::add_damage_fields(s, gk5); // never narrows
  EXPECT_EQ(s.max_flaws(), 12);
  EXPECT_EQ(s.find("flaw_strain")->components, 12);
  EXPECT_EQ(s.record_doubles(), solid_record + 12 + 2 + 2);
  s.resize_real(3);
  EXPECT_EQ(s.flaw_strain.size(), 36u);
  EXPECT_THROW(s.enable_fracture_onset(), std::logic_error); // the store holds particles
  core::ParticleStore hydro(3);
  EXPECT_THROW(hydro.enable_flaws(4), std::logic_error); // no solid fields
}
