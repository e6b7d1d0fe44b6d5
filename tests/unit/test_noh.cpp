#include "shard/analysis/noh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <stdexcept>

using shard::analysis::NohSolution;

namespace {

// Measure of the unit sphere surface in d dimensions, both sides of the plane for d = 1.
double unit_surface(int dim) {
  return dim == 1 ? 2.0 : (dim == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi);
}

} // namespace

TEST(NohSolution, ClassicalPostShockStates) {
  // gamma = 5/3, rho0 = 1, v0 = 1: rho2 = 4, 16, 64 and p2 = rho2 / 3, shock speed 1/3.
  for (int dim = 1; dim <= 3; ++dim) {
    const NohSolution noh(5.0 / 3.0, dim, 1.0, 1.0);
    const double rho2 = std::pow(4.0, dim);
    EXPECT_NEAR(noh.shock_speed(), 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(noh.shock_radius(0.6), 0.2, 1e-15);
    const NohSolution::Point q = noh.at(0.1, 0.6);
    EXPECT_NEAR(q.rho, rho2, 1e-12 * rho2);
    EXPECT_EQ(q.v, 0.0);
    EXPECT_NEAR(q.p, rho2 / 3.0, 1e-12 * rho2);
    EXPECT_NEAR(q.e, 0.5, 1e-15);
    EXPECT_NEAR(q.p, (5.0 / 3.0 - 1.0) * q.rho * q.e, 1e-12 * q.p);
  }
}

TEST(NohSolution, PreShockConvergingFlow) {
  const double rho0 = 1.7;
  const double v0 = 2.3;
  const double t = 0.4;
  for (int dim = 1; dim <= 3; ++dim) {
    const NohSolution noh(1.4, dim, rho0, v0);
    const double r = 3.0 * noh.shock_radius(t);
    const NohSolution::Point q = noh.at(r, t);
    EXPECT_NEAR(q.rho, rho0 * std::pow(1.0 + v0 * t / r, dim - 1), 1e-13 * q.rho);
    EXPECT_EQ(q.v, -v0);
    EXPECT_EQ(q.p, 0.0);
    EXPECT_EQ(q.e, 0.0);
    // Continuity: d(rho)/dt + r^(1-d) d(r^(d-1) rho v)/dr = 0, by central differences.
    const double h = 1e-5;
    const double drho_dt = (noh.at(r, t + h).rho - noh.at(r, t - h).rho) / (2.0 * h);
    auto flux = [&](double rr) { return std::pow(rr, dim - 1) * noh.at(rr, t).rho * (-v0); };
    const double div = (flux(r + h) - flux(r - h)) / (2.0 * h) / std::pow(r, dim - 1);
    EXPECT_NEAR(drho_dt + div, 0.0, 1e-7 * std::abs(drho_dt) + 1e-9);
  }
}

// Mass, momentum and energy fluxes in the frame of the shock balance (Rankine-Hugoniot), with
// the pre-shock state taken just outside R.
TEST(NohSolution, RankineHugoniotAcrossTheShock) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (double g : {1.4, 5.0 / 3.0, 3.0}) {
      const NohSolution noh(g, dim, 1.2, 0.8);
      const double t = 1.5;
      const double R = noh.shock_radius(t);
      const double D = noh.shock_speed();
      const NohSolution::Point up = noh.at(R, t);
      const NohSolution::Point down = noh.at(0.999 * R, t);
      const double mass_up = up.rho * (up.v - D);
      const double mass_down = down.rho * (down.v - D);
      EXPECT_NEAR(mass_up, mass_down, 1e-12 * std::abs(mass_up));
      const double mom_up = mass_up * up.v + up.p;
      const double mom_down = mass_down * down.v + down.p;
      EXPECT_NEAR(mom_up, mom_down, 1e-12 * std::abs(mom_down));
      const double en_up = mass_up * (up.e + 0.5 * up.v * up.v) + up.p * up.v;
      const double en_down = mass_down * (down.e + 0.5 * down.v * down.v) + down.p * down.v;
      EXPECT_NEAR(en_up, en_down, 1e-12 * std::abs(en_up));
      EXPECT_NEAR(up.rho, 1.2 * std::pow((g + 1.0) / (g - 1.0), dim - 1), 1e-12 * up.rho);
    }
  }
}

// All gas initially within X + v0 t is inside X at time t (X beyond the shock).
TEST(NohSolution, MassConservation) {
  const double rho0 = 0.9;
  const double v0 = 1.1;
  const double t = 2.0;
  const double X = 3.0;
  for (int dim = 1; dim <= 3; ++dim) {
    for (double g : {1.4, 5.0 / 3.0}) {
      const NohSolution noh(g, dim, rho0, v0);
      const double R = noh.shock_radius(t);
      ASSERT_LT(R, X);
      // Radial integral of rho r^(d-1) by the midpoint rule on [0, R] and [R, X].
      auto integral = [&](double a, double b) {
        const int n = 100000;
        double sum = 0.0;
        for (int i = 0; i < n; ++i) {
          const double r = a + (i + 0.5) * (b - a) / n;
          sum += noh.at(r, t).rho * std::pow(r, dim - 1);
        }
        return sum * (b - a) / n;
      };
      const double mass = unit_surface(dim) * (integral(0.0, R) + integral(R, X));
      const double expected = rho0 * unit_surface(dim) * std::pow(X + v0 * t, dim) / dim;
      EXPECT_NEAR(mass, expected, 1e-8 * expected) << "gamma " << g << " dim " << dim;
    }
  }
}

TEST(NohSolution, InitialState) {
  const NohSolution noh(5.0 / 3.0, 3, 1.0, 1.0);
  EXPECT_EQ(noh.shock_radius(0.0), 0.0);
  for (double r : {0.0, 0.5, 2.0}) {
    const NohSolution::Point q = noh.at(r, 0.0);
    EXPECT_EQ(q.rho, 1.0);
    EXPECT_EQ(q.v, -1.0);
    EXPECT_EQ(q.p, 0.0);
  }
}

TEST(NohSolution, RejectsInvalidArguments) {
  EXPECT_THROW(NohSolution(1.0, 3, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(NohSolution(1.4, 0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(NohSolution(1.4, 4, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(NohSolution(1.4, 2, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(NohSolution(1.4, 2, 1.0, -1.0), std::invalid_argument);
  const NohSolution noh(1.4, 2, 1.0, 1.0);
  EXPECT_THROW(noh.at(-0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(noh.at(0.1, -1.0), std::invalid_argument);
}
