// The reference isentrope of an equation of state against closed forms, and the Johnson-Cook
// temperature read above it: reversible compression leaves a particle at room temperature,
// dissipated energy heats it by u / c_v.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shard/config/config.hpp"
#include "shard/core/particle_store.hpp"
#include "shard/material/eos/reference_isentrope.hpp"
#include "shard/material/eos/us_up.hpp"
#include "shard/material/solid_response.hpp"

namespace {

using namespace shard;

// 4340 steel, Steinberg's linear Us-Up (the spall decks).
constexpr double rho0 = 7830.0, c0 = 4578.0, s_slope = 1.33;

material::UsUpParameters steel(double gamma0) {
  material::UsUpParameters p;
  p.c0 = c0;
  p.s = s_slope;
  p.gamma0 = gamma0;
  return p;
}

const std::vector<double> density_ratios{0.6, 0.8, 0.95, 0.999, 1.001, 1.05, 1.2, 1.5, 1.9};

// In eta = 1 - rho0 / rho the isentrope is du/deta = p / rho0 (dEta/drho = rho0 / rho^2). With
// Gamma0 = 0 the pressure is the Hugoniot's, p = rho0 c0^2 eta / (1 - s eta)^2 in compression and
// rho0 c0^2 eta in tension, and the integral is closed:
//   u_s = (c0 / s)^2 (1 / (1 - s eta) + ln(1 - s eta) - 1)   (eta > 0),   c0^2 eta^2 / 2 (eta < 0).
double closed_form(double eta) {
  if (eta < 0.0)
    return 0.5 * c0 * c0 * eta * eta;
  const double q = 1.0 - s_slope * eta;
  return c0 * c0 / (s_slope * s_slope) * (1.0 / q + std::log(q) - 1.0);
}

TEST(ReferenceIsentrope, WithoutGruneisenTermMatchesTheClosedForm) {
  const material::UsUp eos(rho0, steel(0.0), -1e300);
  const material::ReferenceIsentrope isentrope(eos, rho0);
  EXPECT_EQ(isentrope.energy(rho0), 0.0);
  for (const double x : density_ratios) {
    const double eta = 1.0 - 1.0 / x;
    EXPECT_NEAR(isentrope.energy(x * rho0), closed_form(eta), 1e-9 * closed_form(eta)) << x;
  }
  // Second order: the elastic energy of the bulk modulus, K eta^2 / (2 rho0) = c0^2 eta^2 / 2.
  const double eta = 1.0 - 1.0 / 1.001;
  EXPECT_NEAR(isentrope.energy(1.001 * rho0), 0.5 * c0 * c0 * eta * eta,
              2.0 * s_slope * eta * 0.5 * c0 * c0 * eta * eta);
}

// With Gamma rho = Gamma0 rho0 the isentrope is linear in u,
//   du/deta = p_H / rho0 - Gamma0 e_H + Gamma0 u,   e_H = p_H eta / (2 rho0) (0 in tension),
// solved by u = exp(Gamma0 eta) int_0^eta exp(-Gamma0 xi) (p_H / rho0 - Gamma0 e_H) dxi,
// here by composite Simpson quadrature.
double linear_ode_solution(double eta, double gamma0) {
  const auto f = [gamma0](double xi) {
    const double k = rho0 * c0 * c0;
    const double q = 1.0 - s_slope * xi;
    const double p_h = xi > 0.0 ? k * xi / (q * q) : k * xi;
    const double e_h = xi > 0.0 ? p_h * xi / (2.0 * rho0) : 0.0;
    return std::exp(-gamma0 * xi) * (p_h / rho0 - gamma0 * e_h);
  };
  const int n = 20000;
  const double h = eta / n;
  double sum = f(0.0) + f(eta);
  for (int i = 1; i < n; ++i)
    sum += (i % 2 == 1 ? 4.0 : 2.0) * f(i * h);
  return std::exp(gamma0 * eta) * sum * h / 3.0;
}

TEST(ReferenceIsentrope, GruneisenIsentropeMatchesTheLinearOdeSolution) {
  const double gamma0 = 1.67;
  const material::UsUp eos(rho0, steel(gamma0), -1e300);
  const material::ReferenceIsentrope isentrope(eos, rho0);
  for (const double x : density_ratios) {
    const double exact = linear_ode_solution(1.0 - 1.0 / x, gamma0);
    EXPECT_NEAR(isentrope.energy(x * rho0), exact, 1e-9 * exact) << x;
  }
}

// Below the tension cut-off the pressure is p_min: du = p_min d rho / rho^2, so the energy grows
// by p_min (1 / rho_c - 1 / rho) below the density rho_c where the cut-off starts. The kink in
// the slope at rho_c falls inside one Runge-Kutta interval, where the scheme is first order: the
// test asks for 1 J/kg (2 mK in steel).
TEST(ReferenceIsentrope, TensionCutOffCapsTheStoredEnergy) {
  const double p_min = -2e9;
  const material::UsUp eos(rho0, steel(0.0), p_min);
  const material::ReferenceIsentrope isentrope(eos, rho0);
  const double eta_c = p_min / (rho0 * c0 * c0); // p = rho0 c0^2 eta in tension
  const double rho_c = rho0 / (1.0 - eta_c);
  for (const double x : {0.6, 0.8, 0.9}) {
    const double rho = x * rho0;
    const double exact = closed_form(eta_c) + p_min * (1.0 / rho_c - 1.0 / rho);
    EXPECT_NEAR(isentrope.energy(rho), exact, 1.0) << x;
  }
}

// Copper with the Taylor bar deck's constants (Steinberg's Us-Up form, Johnson & Cook 1983).
config::Material johnson_cook_copper() {
  config::Material m;
  m.density = 8960.0;
  m.eos.rho0 = 8960.0;
  m.eos.model = material::UsUpParameters{.c0 = 3940.0, .s = 1.489, .gamma0 = 2.02};
  m.strength.shear_modulus = 47.7e9;
  auto& jc = m.strength.model.emplace<material::JohnsonCookParameters>();
  jc.A = 90e6;
  jc.B = 292e6;
  jc.n = 0.31;
  jc.C = 0.025;
  jc.m = 1.09;
  jc.reference_strain_rate = 1.0;
  jc.room_temperature = 294.0;
  jc.melt_temperature = 1356.0;
  jc.specific_heat = 383.0;
  return m;
}

TEST(JohnsonCookTemperature, ReversibleCompressionDoesNotHeat) {
  const auto copper = johnson_cook_copper();
  const material::SolidResponse solid({copper});
  const auto eos = material::make_equation_of_state(copper.eos);
  const material::ReferenceIsentrope isentrope(*eos, copper.eos.rho0);
  core::ParticleStore s(2);
  s.enable_solid();
  s.resize_real(3);
  const double rho[3] = {1.2 * 8960.0, 1.2 * 8960.0, 0.97 * 8960.0};
  // Particle 0 compressed along the isentrope (20%: 39.7 GPa, 309 kJ/kg); particle 1 the same
  // plus 100 K of dissipated energy; particle 2 stretched along the isentrope.
  const double extra[3] = {0.0, 383.0 * 100.0, 0.0};
  for (std::size_t i = 0; i < 3; ++i) {
    s.material[i] = 0;
    s.rho[i] = rho[i];
    s.u[i] = isentrope.energy(rho[i]) + extra[i];
    s.plastic_strain[i] = 0.0;
    s.damage[i] = 0.0;
    s.strain_rate[i] = 0.0;
    for (std::size_t k = 0; k < 6; ++k)
      s.stress_deviator[i * 6 + k] = 0.0;
  }
  EXPECT_GT(s.u[0], 3e5); // read from u alone: 806 K above room temperature
  solid.plastic_return(s, false, 0.0);
  EXPECT_NEAR(s.temperature[0], 294.0, 1e-9);
  EXPECT_NEAR(s.temperature[1], 394.0, 1e-9);
  EXPECT_NEAR(s.temperature[2], 294.0, 1e-9);
}

} // namespace
