// The solid equations of state: Rankine-Hugoniot consistency, continuity of the branches, the
// analytic sound speed against an isentropic finite difference, the tension cut-off, Tillotson's
// regions and reference values, and the deck schema of the `eos` table.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "shard/config/deck.hpp"
#include "shard/material/eos/mie_gruneisen.hpp"
#include "shard/material/eos/tillotson.hpp"
#include "shard/material/eos/us_up.hpp"

namespace {

using namespace shard;
using material::AnalyticEquationOfState;
using material::MieGruneisen;
using material::MieGruneisenParameters;
using material::Tillotson;
using material::TillotsonParameters;
using material::UsUp;
using material::UsUpParameters;

// Copper: Us = 3940 + 1.49 up (m/s), Gamma0 = 1.99, rho0 = 8930 kg/m^3.
constexpr double cu_rho0 = 8930.0;
constexpr double cu_c0 = 3940.0;
constexpr double cu_s = 1.49;
constexpr double cu_gamma0 = 1.99;
const std::vector<double> particle_velocities{100.0, 500.0, 1000.0, 2000.0};

material::MieGruneisenParameters copper_mie_gruneisen(double gamma0, double a, double s2 = 0.0,
                                                      double s3 = 0.0) {
  material::MieGruneisenParameters m;
  m.c0 = cu_c0;
  m.s1 = cu_s;
  m.s2 = s2;
  m.s3 = s3;
  m.gamma0 = gamma0;
  m.a = a;
  return m;
}

material::UsUpParameters copper_us_up() {
  material::UsUpParameters m;
  m.c0 = cu_c0;
  m.s = cu_s;
  m.gamma0 = cu_gamma0;
  return m;
}

// Granite (Benz & Asphaug 1999).
constexpr double granite_rho0 = 2680.0;
material::TillotsonParameters granite() {
  material::TillotsonParameters m;
  m.A = 18e9;
  m.B = 18e9;
  m.a = 0.5;
  m.b = 1.3;
  m.alpha = 5.0;
  m.beta = 5.0;
  m.e0 = 16e6;
  m.e_iv = 3.5e6;
  m.e_cv = 18e6;
  return m;
}

double rel(double x, double ref) {
  return std::abs(x - ref) / std::abs(ref);
}

// A state behind a steady shock running into material at rest at rho0, e = 0.
struct HugoniotState {
  double us, rho, p, e;
};

// The Rankine-Hugoniot jump conditions for shock speed us and particle velocity up: mass
// rho0 us = rho (us - up), momentum p = rho0 us up, energy e = p/2 (1/rho0 - 1/rho) = up^2/2.
HugoniotState jump(double rho0, double us, double up) {
  const HugoniotState h{us, rho0 * us / (us - up), rho0 * us * up, 0.5 * up * up};
  EXPECT_LT(rel(h.e, 0.5 * h.p * (1.0 / rho0 - 1.0 / h.rho)), 1e-14);
  return h;
}

// Steinberg's Us(up): Us = c0 + s1 up + s2 up^2/Us + s3 up^3/Us^2, solved by Newton's method on
// Us^3 - (c0 + s1 up) Us^2 - s2 up^2 Us - s3 up^3 = 0 from the linear value.
double steinberg_shock_speed(const material::MieGruneisenParameters& m, double up) {
  const double lin = m.c0 + m.s1 * up;
  double us = lin;
  for (int it = 0; it < 50; ++it) {
    const double f = us * us * us - lin * us * us - m.s2 * up * up * us - m.s3 * up * up * up;
    const double df = 3.0 * us * us - 2.0 * lin * us - m.s2 * up * up;
    us -= f / df;
  }
  EXPECT_LT(rel(us, lin + m.s2 * up * up / us + m.s3 * up * up * up / (us * us)), 1e-14);
  return us;
}

// c^2 from a central difference along the isentrope de = (p/rho^2) drho (second order: the
// O(drho^2) curvature of e(rho) cancels in the difference).
double isentropic_c2(const material::EquationOfState& eos, double rho, double e) {
  const double p = eos.evaluate(rho, e).p;
  const double drho = 1e-5 * rho;
  const double de = p / (rho * rho) * drho;
  return (eos.evaluate(rho + drho, e + de).p - eos.evaluate(rho - drho, e - de).p) / (2.0 * drho);
}

// The analytic partial derivatives against central differences.
void expect_derivatives(const AnalyticEquationOfState& eos, double rho, double e) {
  const auto d = eos.pressure(rho, e);
  const double hr = 1e-6 * rho;
  const double he = 1e-6 * std::max(std::abs(e), 1e3);
  const double fd_rho = (eos.pressure(rho + hr, e).p - eos.pressure(rho - hr, e).p) / (2.0 * hr);
  const double fd_e = (eos.pressure(rho, e + he).p - eos.pressure(rho, e - he).p) / (2.0 * he);
  EXPECT_LT(rel(d.dp_drho, fd_rho), 1e-6) << "rho = " << rho << ", e = " << e;
  EXPECT_LT(rel(d.dp_du, fd_e), 1e-6) << "rho = " << rho << ", e = " << e;
}

// Value and (dp/drho)_e on either side of rho: equal within 1e-8 relative. The values are
// extrapolated linearly to rho, so that what remains of the gap is O(drho^2).
void expect_continuous_in_rho(const AnalyticEquationOfState& eos, double rho, double e) {
  const double drho = 1e-12 * rho;
  const auto lo = eos.pressure(rho - drho, e);
  const auto hi = eos.pressure(rho + drho, e);
  EXPECT_LT(rel(hi.p - hi.dp_drho * drho, lo.p + lo.dp_drho * drho), 1e-8)
      << "rho = " << rho << ", e = " << e;
  EXPECT_LT(rel(hi.dp_drho, lo.dp_drho), 1e-8) << "rho = " << rho << ", e = " << e;
}

// --- Mie-Grueneisen (Steinberg) ----------------------------------------------------------------

// On the linear Hugoniot (s2 = s3 = 0), p_H = rho0 c0^2 mu (1 + mu) / (1 - (s1 - 1) mu)^2 and
// rho0 e_H = rho0 c0^2 mu^2 / (2 D^2). Steinberg's cold term is p_H - (Gamma0/2 + a/2 mu)
// rho0 c0^2 mu^2/D^2 and his thermal term adds (Gamma0 + a mu) rho0 e_H, which is exactly that:
// p(rho_H, e_H) = p_H for every Gamma0 and a, not only for Gamma0 = a = 0.
TEST(SolidEosMieGruneisen, LinearHugoniotIsExact) {
  for (const auto& [gamma0, a] :
       std::vector<std::pair<double, double>>{{0.0, 0.0}, {cu_gamma0, 0.0}, {cu_gamma0, 0.47}}) {
    const MieGruneisen eos(cu_rho0, copper_mie_gruneisen(gamma0, a));
    for (const double up : particle_velocities) {
      const auto h = jump(cu_rho0, cu_c0 + cu_s * up, up);
      EXPECT_LT(rel(eos.evaluate(h.rho, h.e).p, h.p), 1e-10)
          << "Gamma0 = " << gamma0 << ", a = " << a << ", up = " << up;
    }
  }
}

// With Gamma0 = a = 0 the cold term alone is the linear Hugoniot pressure.
TEST(SolidEosMieGruneisen, ColdTermIsHugoniotWithoutGamma) {
  const MieGruneisen eos(cu_rho0, copper_mie_gruneisen(0.0, 0.0));
  for (const double up : particle_velocities) {
    const auto h = jump(cu_rho0, cu_c0 + cu_s * up, up);
    EXPECT_LT(rel(eos.evaluate(h.rho, 0.0).p, h.p), 1e-10) << "up = " << up;
  }
}

// With s2, s3 the same algebra holds for Steinberg's non-linear Us(up): eta = up/Us and
// 1 - s1 eta - s2 eta^2 - s3 eta^3 = D/(1 + mu).
TEST(SolidEosMieGruneisen, NonlinearHugoniotIsExact) {
  const auto m = copper_mie_gruneisen(cu_gamma0, 0.47, 0.3, -0.2);
  const MieGruneisen eos(cu_rho0, m);
  for (const double up : particle_velocities) {
    const auto h = jump(cu_rho0, steinberg_shock_speed(m, up), up);
    EXPECT_LT(rel(eos.evaluate(h.rho, h.e).p, h.p), 1e-10) << "up = " << up;
  }
}

TEST(SolidEosMieGruneisen, ContinuousAcrossReferenceDensity) {
  const MieGruneisen eos(cu_rho0, copper_mie_gruneisen(cu_gamma0, 0.47, 0.3, -0.2));
  for (const double e : {1e3, 1e5, 1e6})
    expect_continuous_in_rho(eos, cu_rho0, e);
  // Expansion branch at mu = 0: p = Gamma0 rho0 e.
  EXPECT_DOUBLE_EQ(eos.pressure(cu_rho0, 1e5).p, cu_gamma0 * cu_rho0 * 1e5);
}

TEST(SolidEosMieGruneisen, Derivatives) {
  const MieGruneisen eos(cu_rho0, copper_mie_gruneisen(cu_gamma0, 0.47, 0.3, -0.2));
  for (const double mu : {-0.1, -0.01, 0.01, 0.1, 0.3})
    for (const double e : {0.0, 1e5, 1e6})
      expect_derivatives(eos, cu_rho0 * (1.0 + mu), e);
}

// --- us-up -------------------------------------------------------------------------------------

TEST(SolidEosUsUp, HugoniotIsExact) {
  const UsUp eos(cu_rho0, copper_us_up());
  for (const double up : particle_velocities) {
    const auto h = jump(cu_rho0, cu_c0 + cu_s * up, up);
    EXPECT_LT(rel(eos.evaluate(h.rho, h.e).p, h.p), 1e-10) << "up = " << up;
    // Off the Hugoniot energy the thermal term is Gamma0 rho0 (e - e_H).
    EXPECT_LT(rel(eos.evaluate(h.rho, h.e + 1e4).p, h.p + cu_gamma0 * cu_rho0 * 1e4), 1e-10);
  }
}

TEST(SolidEosUsUp, ContinuousAcrossReferenceDensity) {
  const UsUp eos(cu_rho0, copper_us_up());
  for (const double e : {1e3, 1e5, 1e6})
    expect_continuous_in_rho(eos, cu_rho0, e);
  EXPECT_DOUBLE_EQ(eos.pressure(cu_rho0, 1e5).p, cu_gamma0 * cu_rho0 * 1e5);
}

TEST(SolidEosUsUp, Derivatives) {
  const UsUp eos(cu_rho0, copper_us_up());
  for (const double mu : {-0.1, -0.01, 0.01, 0.1, 0.3})
    for (const double e : {0.0, 1e5, 1e6})
      expect_derivatives(eos, cu_rho0 * (1.0 + mu), e);
}

// --- Tillotson ---------------------------------------------------------------------------------

TEST(SolidEosTillotson, ReferenceState) {
  const Tillotson eos(granite_rho0, granite());
  const auto s = eos.evaluate(granite_rho0, 0.0);
  EXPECT_EQ(s.p, 0.0);
  // c^2 = (dp/drho)_e = A/rho0 at rho0, e = 0.
  EXPECT_LT(rel(s.cs, std::sqrt(18e9 / granite_rho0)), 1e-14);
}

// Hand-computed points, one per region (granite). With eta = rho/rho0, mu = eta - 1,
// omega = e/(e0 eta^2) + 1, z = 1/eta - 1:
TEST(SolidEosTillotson, HandComputedPoints) {
  const Tillotson eos(granite_rho0, granite());
  // Compressed, rho = 3000, e = 1 MJ/kg: eta = 1.119402985, omega = 1.049877778,
  // p = (0.5 + 1.3/omega) 3e9 + 18e9 mu + 18e9 mu^2 = 5.214706e9 + 2.149254e9 + 0.256627e9.
  EXPECT_LT(rel(eos.evaluate(3000.0, 1e6).p, 7.620599157884626e9), 1e-12);
  // Expanded cold, rho = 2400, e = 1 MJ/kg (< e_iv): the compressed form, eta = 0.895522388,
  // omega = 1.077934028, p = 3.094426e9 - 1.880597e9 + 0.196480e9.
  EXPECT_LT(rel(eos.evaluate(2400.0, 1e6).p, 2.410309013906593e9), 1e-12);
  // Expanded hot, rho = 2000, e = 30 MJ/kg (> e_cv): eta = 0.746268657, omega = 4.36675,
  // z = 0.34, p = 3e10 + [1.3 rho e/omega - 18e9 0.253731 exp(-1.7)] exp(-0.578).
  EXPECT_LT(rel(eos.evaluate(2000.0, 3e7).p, 3.955298525077562e10), 1e-12);
  // Hybrid, rho = 2400, e = 10 MJ/kg: p_c = 2.7850472010581e10, p_e = 2.7400567978267e10
  // (z = 0.116667), p = (6.5e6 p_e + 8e6 p_c) / 14.5e6.
  EXPECT_LT(rel(eos.evaluate(2400.0, 1e7).p, 2.7648790892647263e10), 1e-12);
}

TEST(SolidEosTillotson, ContinuousBetweenRegions) {
  const auto m = granite();
  const Tillotson eos(granite_rho0, m);
  // Compressed against expanded (hot and hybrid) at eta = 1: value and (dp/drho)_e.
  for (const double e : {1e7, 2e7, 5e7})
    expect_continuous_in_rho(eos, granite_rho0, e);
  // Cold against hybrid at e_iv, hybrid against hot at e_cv (rho < rho0): the pressure and
  // (dp/drho)_e; (dp/de)_rho has a kink there.
  for (const double rho : {2000.0, 2400.0, 2600.0})
    for (const double e : {m.e_iv, m.e_cv}) {
      const auto lo = eos.pressure(rho, e * (1.0 - 1e-12));
      const auto hi = eos.pressure(rho, e * (1.0 + 1e-12));
      EXPECT_LT(rel(hi.p, lo.p), 1e-8) << "rho = " << rho << ", e = " << e;
      EXPECT_LT(rel(hi.dp_drho, lo.dp_drho), 1e-8) << "rho = " << rho << ", e = " << e;
    }
  // The branches themselves agree at eta = 1 for any e.
  EXPECT_LT(rel(eos.expanded(granite_rho0, 3e7).p, eos.compressed(granite_rho0, 3e7).p), 1e-14);
}

TEST(SolidEosTillotson, Derivatives) {
  const Tillotson eos(granite_rho0, granite());
  for (const double rho : {2000.0, 2400.0, 3000.0, 4000.0})
    for (const double e : {0.0, 1e6, 1e7, 3e7})
      expect_derivatives(eos, rho, e);
}

// --- all solid models --------------------------------------------------------------------------

struct Case {
  std::string name;
  std::shared_ptr<AnalyticEquationOfState> eos;
  std::vector<std::pair<double, double>> states; // (rho, e) away from region boundaries
};

std::vector<Case> all_cases() {
  return {
      {"mie-gruneisen",
       std::make_shared<MieGruneisen>(cu_rho0, copper_mie_gruneisen(cu_gamma0, 0.47, 0.3, -0.2)),
       {{0.95 * cu_rho0, 1e4}, {1.02 * cu_rho0, 0.0}, {1.1 * cu_rho0, 1e5}, {1.3 * cu_rho0, 1e6}}},
      {"us-up",
       std::make_shared<UsUp>(cu_rho0, copper_us_up()),
       {{0.95 * cu_rho0, 1e4}, {1.02 * cu_rho0, 0.0}, {1.1 * cu_rho0, 1e5}, {1.3 * cu_rho0, 1e6}}},
      {"tillotson",
       std::make_shared<Tillotson>(granite_rho0, granite()),
       {{2600.0, 1e6}, {2400.0, 1e7}, {2000.0, 3e7}, {3000.0, 1e6}, {4000.0, 1e7}}},
  };
}

TEST(SolidEos, SoundSpeedIsIsentropicDerivative) {
  for (const auto& c : all_cases())
    for (const auto& [rho, e] : c.states) {
      const double cs = c.eos->evaluate(rho, e).cs;
      EXPECT_LT(rel(cs * cs, isentropic_c2(*c.eos, rho, e)), 1e-6)
          << c.name << ": rho = " << rho << ", e = " << e;
    }
}

// Where c^2 < 0 (strong tension) the sound speed is floored at 1e-3 of the reference value.
TEST(SolidEos, SoundSpeedFloor) {
  const MieGruneisen mg(cu_rho0, copper_mie_gruneisen(cu_gamma0, 0.0));
  // Expansion, e = 0: c^2 = c0^2 [1 + Gamma0 mu/(1 + mu)^2], negative at mu = -0.5 ...
  EXPECT_DOUBLE_EQ(mg.evaluate(0.5 * cu_rho0, 0.0).cs, 1e-3 * cu_c0);
  // ... positive, and not floored, at mu = -0.1.
  const double mu = -0.1;
  EXPECT_LT(rel(mg.evaluate((1.0 + mu) * cu_rho0, 0.0).cs,
                cu_c0 * std::sqrt(1.0 + cu_gamma0 * mu / ((1.0 + mu) * (1.0 + mu)))),
            1e-14);
}

TEST(SolidEos, TensionCutOff) {
  const double p_min = -1e9;
  struct Pair {
    std::shared_ptr<AnalyticEquationOfState> uncut, cut;
    double rho0;
  };
  const std::vector<Pair> pairs{
      {std::make_shared<MieGruneisen>(cu_rho0, copper_mie_gruneisen(cu_gamma0, 0.0)),
       std::make_shared<MieGruneisen>(cu_rho0, copper_mie_gruneisen(cu_gamma0, 0.0), p_min),
       cu_rho0},
      {std::make_shared<UsUp>(cu_rho0, copper_us_up()),
       std::make_shared<UsUp>(cu_rho0, copper_us_up(), p_min), cu_rho0},
      {std::make_shared<Tillotson>(granite_rho0, granite()),
       std::make_shared<Tillotson>(granite_rho0, granite(), p_min), granite_rho0}};
  for (const auto& [uncut, cut, rho0] : pairs) {
    EXPECT_EQ(cut->p_min(), p_min);
    EXPECT_EQ(uncut->p_min(), -std::numeric_limits<double>::infinity());
    // Strong tension: p = p_min, the sound speed that of the uncut state.
    const auto t_uncut = uncut->evaluate(0.9 * rho0, 0.0);
    const auto t_cut = cut->evaluate(0.9 * rho0, 0.0);
    ASSERT_LT(t_uncut.p, p_min);
    EXPECT_EQ(t_cut.p, p_min);
    EXPECT_EQ(t_cut.cs, t_uncut.cs);
    // Mild tension and compression: unchanged.
    for (const double f : {0.999, 1.0, 1.1}) {
      EXPECT_EQ(cut->evaluate(f * rho0, 1e3).p, uncut->evaluate(f * rho0, 1e3).p);
      EXPECT_GE(cut->evaluate(f * rho0, 1e3).p, p_min);
    }
  }
  EXPECT_THROW(UsUp(cu_rho0, copper_us_up(), 1.0), std::invalid_argument);
}

TEST(SolidEos, RejectsInvalidParameters) {
  auto mg = copper_mie_gruneisen(cu_gamma0, 0.0);
  mg.c0 = 0.0;
  EXPECT_THROW(MieGruneisen(cu_rho0, mg), std::invalid_argument);
  EXPECT_THROW(UsUp(0.0, copper_us_up()), std::invalid_argument);
  auto t = granite();
  t.e_cv = t.e_iv;
  EXPECT_THROW(Tillotson(granite_rho0, t), std::invalid_argument);
}

// --- the deck schema and the registry ----------------------------------------------------------

config::Config deck_with_eos(const std::string& eos) {
  return config::parse_deck(R"([run]
title = "eos"
geometry = "1d"
end_time = 1e-6

[[material]]
name = "m"
density = 8930.0
eos = )" + eos + R"(

[[body]]
material = "m"
shape = { type = "segment", min = [0.0], max = [1.0] }
spacing = 0.1
)",
                            "eos.toml");
}

TEST(SolidEos, DeckReadsMieGruneisen) {
  const auto c = deck_with_eos(
      R"({ type = "mie-gruneisen", c0 = 3940, s1 = 1.49, gamma0 = 1.99, p_min = -1e9 })");
  const auto& p = c.materials[0].eos;
  ASSERT_TRUE(std::holds_alternative<MieGruneisenParameters>(p.model));
  const auto& mg = std::get<MieGruneisenParameters>(p.model);
  EXPECT_EQ(p.rho0, 8930.0);
  EXPECT_EQ(mg.c0, 3940.0);
  EXPECT_EQ(mg.s1, 1.49);
  EXPECT_EQ(mg.s2, 0.0);
  EXPECT_EQ(mg.s3, 0.0);
  EXPECT_EQ(mg.gamma0, 1.99);
  EXPECT_EQ(mg.a, 0.0);
  EXPECT_EQ(p.p_min, -1e9);
  const auto eos = material::make_equation_of_state(p);
  const auto h = jump(cu_rho0, cu_c0 + cu_s * 500.0, 500.0);
  EXPECT_LT(rel(eos->evaluate(h.rho, h.e).p, h.p), 1e-10);
  EXPECT_EQ(eos->evaluate(0.9 * cu_rho0, 0.0).p, -1e9);
}

TEST(SolidEos, DeckReadsUsUp) {
  const auto c = deck_with_eos(R"({ type = "us-up", c0 = 3940, s = 1.49, gamma0 = 1.99 })");
  const auto& p = c.materials[0].eos;
  ASSERT_TRUE(std::holds_alternative<UsUpParameters>(p.model));
  EXPECT_EQ(std::get<UsUpParameters>(p.model).s, 1.49);
  EXPECT_EQ(p.p_min, -std::numeric_limits<double>::infinity());
  const auto eos = material::make_equation_of_state(p);
  const auto h = jump(cu_rho0, cu_c0 + cu_s * 1000.0, 1000.0);
  EXPECT_LT(rel(eos->evaluate(h.rho, h.e).p, h.p), 1e-10);
}

TEST(SolidEos, DeckReadsTillotson) {
  const auto c =
      deck_with_eos(R"({ type = "tillotson", A = 18e9, B = 18e9, a = 0.5, b = 1.3, alpha = 5, )"
                    R"(beta = 5, e0 = 16e6, e_iv = 3.5e6, e_cv = 18e6 })");
  const auto& p = c.materials[0].eos;
  ASSERT_TRUE(std::holds_alternative<TillotsonParameters>(p.model));
  EXPECT_EQ(std::get<TillotsonParameters>(p.model).A, 18e9);
  EXPECT_EQ(std::get<TillotsonParameters>(p.model).e_cv, 18e6);
  const auto eos = material::make_equation_of_state(p);
  EXPECT_EQ(eos->evaluate(8930.0, 0.0).p, 0.0);
  EXPECT_LT(rel(eos->evaluate(8930.0, 0.0).cs, std::sqrt(18e9 / 8930.0)), 1e-14);
}

TEST(SolidEos, DeckRejectsTillotsonEnergies) {
  try {
    deck_with_eos(R"({ type = "tillotson", A = 18e9, B = 18e9, a = 0.5, b = 1.3, alpha = 5, )"
                  R"(beta = 5, e0 = 16e6, e_iv = 3.5e6, e_cv = 3e6 })");
    ADD_FAILURE() << "deck accepted";
  } catch (const config::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("eos.toml:9:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("key 'e_cv' in [[material]].eos must exceed e_iv"),
              std::string::npos)
        << e.what();
  }
}

} // namespace
