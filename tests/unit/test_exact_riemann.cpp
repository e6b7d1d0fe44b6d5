#include "shard/analysis/exact_riemann.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>

using shard::analysis::ExactRiemann;
using shard::analysis::GasState;

namespace {

constexpr double gamma_air = 1.4;

struct ToroCase {
  GasState left;
  GasState right;
  double p_star, u_star, rho_star_left, rho_star_right; // as printed by Toro
  double tolerance; // relative, about half a unit in the last printed digit
};

// The five test problems of Toro 2009, sec. 4.3, with the star states tabulated there
// (gamma = 1.4).
const ToroCase toro_cases[] = {
    {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 0.92745, 0.42632, 0.26557, 2e-5},
    {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 0.0, 0.02185, 0.02185, 3e-3},
    {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975, 0.57506, 5.99924, 1e-5},
    {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633, 5.99242, 0.57511, 1e-5},
    {{5.99924, 19.5975, 460.894},
     {5.99242, -6.19633, 46.0950},
     1691.64,
     8.68975,
     14.2823,
     31.0426,
     1e-5},
};

double total_energy(const GasState& s) {
  return s.p / (gamma_air - 1.0) + 0.5 * s.rho * s.u * s.u;
}

// Mass, momentum and energy fluxes through a discontinuity moving at speed S: their jumps vanish
// (Rankine-Hugoniot conditions, Toro 2009, eq. 3.57).
void expect_rankine_hugoniot(const GasState& a, const GasState& b, double S) {
  const double mass_a = a.rho * (a.u - S);
  const double mass_b = b.rho * (b.u - S);
  EXPECT_NEAR(mass_a, mass_b, 1e-10 * (std::abs(mass_a) + 1.0));
  const double mom_a = a.rho * a.u * (a.u - S) + a.p;
  const double mom_b = b.rho * b.u * (b.u - S) + b.p;
  EXPECT_NEAR(mom_a, mom_b, 1e-10 * (std::abs(mom_a) + 1.0));
  const double en_a = total_energy(a) * (a.u - S) + a.p * a.u;
  const double en_b = total_energy(b) * (b.u - S) + b.p * b.u;
  EXPECT_NEAR(en_a, en_b, 1e-10 * (std::abs(en_a) + 1.0));
}

void expect_state_near(const GasState& a, const GasState& b, double tol) {
  EXPECT_NEAR(a.rho, b.rho, tol * (1.0 + std::abs(b.rho)));
  EXPECT_NEAR(a.u, b.u, tol * (1.0 + std::abs(b.u)));
  EXPECT_NEAR(a.p, b.p, tol * (1.0 + std::abs(b.p)));
}

} // namespace

TEST(ExactRiemann, SodStarState) {
  const ExactRiemann sod({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, gamma_air);
  EXPECT_NEAR(sod.p_star(), 0.30313, 1e-5);
  EXPECT_NEAR(sod.u_star(), 0.92745, 1e-5);
  EXPECT_NEAR(sod.rho_star_left(), 0.42632, 1e-5);
  EXPECT_NEAR(sod.rho_star_right(), 0.26557, 1e-5);
  EXPECT_EQ(sod.left_wave(), ExactRiemann::Wave::rarefaction);
  EXPECT_EQ(sod.right_wave(), ExactRiemann::Wave::shock);
}

TEST(ExactRiemann, ToroStarStates) {
  for (const ToroCase& c : toro_cases) {
    const ExactRiemann r(c.left, c.right, gamma_air);
    EXPECT_NEAR(r.p_star(), c.p_star, c.tolerance * c.p_star);
    EXPECT_NEAR(r.u_star(), c.u_star, c.tolerance * std::abs(c.u_star) + 1e-12);
    EXPECT_NEAR(r.rho_star_left(), c.rho_star_left, c.tolerance * c.rho_star_left);
    EXPECT_NEAR(r.rho_star_right(), c.rho_star_right, c.tolerance * c.rho_star_right);
  }
}

TEST(ExactRiemann, WavePatterns) {
  const ExactRiemann test2(toro_cases[1].left, toro_cases[1].right, gamma_air);
  EXPECT_EQ(test2.left_wave(), ExactRiemann::Wave::rarefaction);
  EXPECT_EQ(test2.right_wave(), ExactRiemann::Wave::rarefaction);
  EXPECT_NEAR(test2.rho_star_left(), test2.rho_star_right(), 1e-14);

  const ExactRiemann test3(toro_cases[2].left, toro_cases[2].right, gamma_air);
  EXPECT_EQ(test3.left_wave(), ExactRiemann::Wave::rarefaction);
  EXPECT_EQ(test3.right_wave(), ExactRiemann::Wave::shock);

  const ExactRiemann test5(toro_cases[4].left, toro_cases[4].right, gamma_air);
  EXPECT_EQ(test5.left_wave(), ExactRiemann::Wave::shock);
  EXPECT_EQ(test5.right_wave(), ExactRiemann::Wave::shock);
}

// The pressure function vanishes at p*, and u* satisfies both wave curves (Toro 2009, eq. 4.5).
TEST(ExactRiemann, StarStateLiesOnBothWaveCurves) {
  for (const ToroCase& c : toro_cases) {
    const ExactRiemann r(c.left, c.right, gamma_air);
    const GasState star_left{r.rho_star_left(), r.u_star(), r.p_star()};
    const GasState star_right{r.rho_star_right(), r.u_star(), r.p_star()};
    if (r.left_wave() == ExactRiemann::Wave::shock) {
      expect_rankine_hugoniot(c.left, star_left, r.left_head_speed());
    } else {
      // Isentropic fan: entropy and the Riemann invariant u + 2a/(gamma-1) are carried across.
      EXPECT_NEAR(star_left.p / std::pow(star_left.rho, gamma_air),
                  c.left.p / std::pow(c.left.rho, gamma_air),
                  1e-12 * c.left.p / std::pow(c.left.rho, gamma_air));
      const double a_l = std::sqrt(gamma_air * c.left.p / c.left.rho);
      const double a_star = std::sqrt(gamma_air * star_left.p / star_left.rho);
      EXPECT_NEAR(star_left.u + 2.0 * a_star / (gamma_air - 1.0),
                  c.left.u + 2.0 * a_l / (gamma_air - 1.0), 1e-10 * (1.0 + a_l));
    }
    if (r.right_wave() == ExactRiemann::Wave::shock) {
      expect_rankine_hugoniot(star_right, c.right, r.right_head_speed());
    } else {
      EXPECT_NEAR(star_right.p / std::pow(star_right.rho, gamma_air),
                  c.right.p / std::pow(c.right.rho, gamma_air),
                  1e-12 * c.right.p / std::pow(c.right.rho, gamma_air));
      const double a_r = std::sqrt(gamma_air * c.right.p / c.right.rho);
      const double a_star = std::sqrt(gamma_air * star_right.p / star_right.rho);
      EXPECT_NEAR(star_right.u - 2.0 * a_star / (gamma_air - 1.0),
                  c.right.u - 2.0 * a_r / (gamma_air - 1.0), 1e-10 * (1.0 + a_r));
    }
  }
}

TEST(ExactRiemann, SodSampledRegions) {
  const GasState left{1.0, 0.0, 1.0};
  const GasState right{0.125, 0.0, 0.1};
  const ExactRiemann sod(left, right, gamma_air);
  const double a_l = std::sqrt(gamma_air);

  // Left rarefaction head at u_L - a_L, tail at u* - a*_L; contact at u*; shock beyond.
  EXPECT_NEAR(sod.left_head_speed(), -a_l, 1e-14);
  EXPECT_LT(sod.left_tail_speed(), sod.u_star());
  EXPECT_GT(sod.right_head_speed(), sod.u_star());
  EXPECT_DOUBLE_EQ(sod.right_head_speed(), sod.right_tail_speed());

  expect_state_near(sod.sample(-10.0), left, 0.0);
  expect_state_near(sod.sample(10.0), right, 0.0);
  const double between_tail_and_contact = 0.5 * (sod.left_tail_speed() + sod.u_star());
  expect_state_near(sod.sample(between_tail_and_contact),
                    {sod.rho_star_left(), sod.u_star(), sod.p_star()}, 0.0);
  const double between_contact_and_shock = 0.5 * (sod.u_star() + sod.right_head_speed());
  expect_state_near(sod.sample(between_contact_and_shock),
                    {sod.rho_star_right(), sod.u_star(), sod.p_star()}, 0.0);

  // Inside the fan: C+ characteristic x/t = u - a, isentropic, constant Riemann invariant.
  const double s = 0.5 * (sod.left_head_speed() + sod.left_tail_speed());
  const GasState fan = sod.sample(s);
  const double a = std::sqrt(gamma_air * fan.p / fan.rho);
  EXPECT_NEAR(fan.u - a, s, 1e-13);
  EXPECT_NEAR(fan.p / std::pow(fan.rho, gamma_air), 1.0, 1e-13);
  EXPECT_NEAR(fan.u + 2.0 * a / (gamma_air - 1.0), 2.0 * a_l / (gamma_air - 1.0), 1e-13);
  EXPECT_LT(fan.rho, left.rho);
  EXPECT_GT(fan.rho, sod.rho_star_left());
}

TEST(ExactRiemann, ContinuityAtRarefactionEdges) {
  const double eps = 1e-9;
  for (const ToroCase& c : toro_cases) {
    const ExactRiemann r(c.left, c.right, gamma_air);
    const double scale = 1.0 + std::abs(r.left_head_speed()) + std::abs(r.right_head_speed());
    if (r.left_wave() == ExactRiemann::Wave::rarefaction) {
      expect_state_near(r.sample(r.left_head_speed() - eps * scale),
                        r.sample(r.left_head_speed() + eps * scale), 1e-6);
      expect_state_near(r.sample(r.left_tail_speed() - eps * scale),
                        r.sample(r.left_tail_speed() + eps * scale), 1e-6);
      expect_state_near(r.sample(r.left_tail_speed()), {r.rho_star_left(), r.u_star(), r.p_star()},
                        1e-12);
    }
    if (r.right_wave() == ExactRiemann::Wave::rarefaction) {
      expect_state_near(r.sample(r.right_head_speed() - eps * scale),
                        r.sample(r.right_head_speed() + eps * scale), 1e-6);
      expect_state_near(r.sample(r.right_tail_speed() - eps * scale),
                        r.sample(r.right_tail_speed() + eps * scale), 1e-6);
      expect_state_near(r.sample(r.right_tail_speed()),
                        {r.rho_star_right(), r.u_star(), r.p_star()}, 1e-12);
    }
  }
}

TEST(ExactRiemann, SampledJumpsSatisfyRankineHugoniot) {
  const double eps = 1e-9;
  for (const ToroCase& c : toro_cases) {
    const ExactRiemann r(c.left, c.right, gamma_air);
    if (r.left_wave() == ExactRiemann::Wave::shock) {
      const double S = r.left_head_speed();
      expect_rankine_hugoniot(r.sample(S - eps), r.sample(S + eps), S);
    }
    if (r.right_wave() == ExactRiemann::Wave::shock) {
      const double S = r.right_head_speed();
      expect_rankine_hugoniot(r.sample(S - eps), r.sample(S + eps), S);
    }
    // Across the contact only the density jumps.
    const GasState l = r.sample(r.u_star() - eps);
    const GasState rr = r.sample(r.u_star() + eps);
    EXPECT_DOUBLE_EQ(l.p, rr.p);
    EXPECT_DOUBLE_EQ(l.u, rr.u);
    EXPECT_DOUBLE_EQ(l.rho, r.rho_star_left());
    EXPECT_DOUBLE_EQ(rr.rho, r.rho_star_right());
  }
}

TEST(ExactRiemann, MirrorSymmetry) {
  for (const ToroCase& c : toro_cases) {
    const ExactRiemann r(c.left, c.right, gamma_air);
    const ExactRiemann m({c.right.rho, -c.right.u, c.right.p}, {c.left.rho, -c.left.u, c.left.p},
                         gamma_air);
    EXPECT_NEAR(m.p_star(), r.p_star(), 1e-12 * r.p_star());
    EXPECT_NEAR(m.u_star(), -r.u_star(), 1e-12 * (1.0 + std::abs(r.u_star())));
    EXPECT_NEAR(m.rho_star_left(), r.rho_star_right(), 1e-12 * r.rho_star_right());
    EXPECT_NEAR(m.rho_star_right(), r.rho_star_left(), 1e-12 * r.rho_star_left());
    for (double s : {-3.0, -1.0, -0.2, 0.3, 0.9, 2.5}) {
      const GasState a = r.sample(s);
      const GasState b = m.sample(-s);
      expect_state_near(b, {a.rho, -a.u, a.p}, 1e-11);
    }
  }
}

TEST(ExactRiemann, UniformStateIsUnchanged) {
  const GasState s{1.3, 0.7, 2.1};
  const ExactRiemann r(s, s, 5.0 / 3.0);
  EXPECT_NEAR(r.p_star(), s.p, 1e-14);
  EXPECT_NEAR(r.u_star(), s.u, 1e-14);
  expect_state_near(r.sample(0.0), s, 1e-14);
}

TEST(ExactRiemann, RejectsVacuumAndInvalidStates) {
  // u_R - u_L = 10 exceeds 2 (a_L + a_R) / (gamma - 1) = 7.48.
  EXPECT_THROW(ExactRiemann({1.0, -5.0, 0.4}, {1.0, 5.0, 0.4}, gamma_air), std::invalid_argument);
  EXPECT_THROW(ExactRiemann({0.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, gamma_air), std::invalid_argument);
  EXPECT_THROW(ExactRiemann({1.0, 0.0, 1.0}, {1.0, 0.0, -1.0}, gamma_air), std::invalid_argument);
  EXPECT_THROW(ExactRiemann({1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, 1.0), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ExactRiemann({1.0, nan, 1.0}, {1.0, 0.0, 1.0}, gamma_air), std::invalid_argument);
}
