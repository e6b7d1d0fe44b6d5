// The boundaries and constraints of solid problems: clamped regions hold their prescribed
// velocity and drive the material like a piston; particles leaving the active box or exceeding
// the velocity cut-off become inert free-flyers; a rigid wall with Coulomb friction removes
// tangential momentum in proportion mu to the normal momentum it reverses, and turns the work
// into heat.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "shard/config/deck.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

constexpr const char* copper_1d = R"(
[[material]]
name = "copper"
density = 8930.0
eos = { type = "mie-gruneisen", c0 = 3940.0, s1 = 0.0, gamma0 = 0.0 }
strength = { type = "elastic", shear_modulus = 45.0e9 }
)";

double momentum(const verification::Run& run, const std::vector<double>& m, int axis) {
  double p = 0.0;
  for (std::size_t i = 0; i < run.id.size(); ++i)
    p += m[i] * run.v[i * static_cast<std::size_t>(run.dim) + static_cast<std::size_t>(axis)];
  return p;
}

} // namespace

TEST(Boundaries, ClampedPistonDrivesAnElasticWave) {
  // The left 0.1 mm of a copper bar at rest is clamped to move at +1 m/s: an elastic wave runs
  // ahead of it with sigma_xx = -rho0 c_L v behind.
  const std::string deck = std::string(R"(
[run]
title = "clamped piston"
geometry = "1d"
end_time = 5.0e-7
[sph]
kernel = "wendland-c4"
h_over_dx = 2.0
density = "continuity"
[[body]]
material = "copper"
shape = { type = "segment", min = [0.0], max = [4.0e-3] }
spacing = 1.0e-5
[[boundary]]
type = "clamped"
min = [0.0]
max = [1.0e-4]
velocity = [1.0]
)") + copper_1d;
  const auto cfg = config::parse_deck(deck, "clamped.toml");
  const auto run = verification::run(cfg);
  const double t = run.summary.time;
  const double cl = std::sqrt((8930.0 * 3940.0 * 3940.0 + 4.0 * 45e9 / 3.0) / 8930.0);
  int clamped = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < run.id.size(); ++i) {
    const double x0 = 5e-6 + 1e-5 * static_cast<double>(run.id[i]); // lattice cell centres
    if (x0 <= 1e-4) {
      ++clamped;
      worst = std::max({worst, std::abs(run.v[i] - 1.0), std::abs(run.x[i] - (x0 + t)) / 1e-5});
    }
  }
  const double behind = verification::mean_in(run, run.sigma_xx, 0.3e-3, 0.3 * cl * t);
  std::printf("[measured] clamped piston: %d clamped particles, worst velocity/position error "
              "%.1e, sigma_xx behind %.4g MPa (-rho0 c_L v = %.4g MPa)\n",
              clamped, worst, 1e-6 * behind, -1e-6 * 8930.0 * cl);
  EXPECT_EQ(clamped, 10);
  EXPECT_LT(worst, 1e-12); // prescribed exactly: round-off, measured 1.9e-14 (2026-12)
  // The acoustic jump within 2%, the elastic wave's criterion; measured -0.034% (2026-12), 10x.
  EXPECT_NEAR(behind / (-8930.0 * cl * 1.0), 1.0, 0.02);
  EXPECT_NEAR(behind / (-8930.0 * cl * 1.0), 1.0, 5e-3);
}

TEST(Boundaries, ActiveBoxAndVelocityCutOffMakeFreeFlyers) {
  // Two gas slabs: one drifts out of the active box, the other is faster than the cut-off.
  const auto cfg = config::parse_deck(R"(
[run]
title = "free flyers"
geometry = "1d"
end_time = 0.2
[sph]
active_box = { min = [-1.0], max = [1.2] }
max_velocity = 5.0
[[material]]
name = "gas"
density = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
[[body]]
material = "gas"
shape = { type = "segment", min = [0.0], max = [1.0] }
spacing = 0.05
velocity = [3.0]
internal_energy = 1e-8
[[body]]
material = "gas"
shape = { type = "segment", min = [-0.9], max = [-0.5] }
spacing = 0.05
velocity = [6.0]
internal_energy = 1e-8
)",
                                      "flyers.toml");
  const auto run = verification::run(cfg);
  // Particles of the first slab that started beyond x = 1.2 - 0.6 left the box (8 of them);
  // all of the second slab is above the cut-off from the start and flies through the first
  // without touching it. Inert particles fly at their last velocity.
  int inert_fast = 0, inert_box = 0;
  for (std::size_t i = 0; i < run.id.size(); ++i) {
    if (std::abs(run.v[i] - 6.0) < 1e-12)
      ++inert_fast;
    else if (run.x[i] > 1.2 && std::abs(run.v[i] - 3.0) < 1e-3)
      ++inert_box;
  }
  std::printf("[measured] free flyers: %lld deactivated, %d above the cut-off, %d out of the box\n",
              static_cast<long long>(run.summary.deactivated), inert_fast, inert_box);
  EXPECT_EQ(inert_fast, 8);
  EXPECT_EQ(inert_box, 8);
  EXPECT_EQ(run.summary.deactivated, inert_fast + inert_box);
}

TEST(Boundaries, WallFrictionRemovesMuTimesTheNormalImpulse) {
  // An elastic block hits a wall obliquely (v_n = -10 m/s, v_t = 50 m/s) and bounces. It slides
  // all the time (mu Delta v_n is far below v_t), so the friction impulse is mu times the normal
  // one: Delta p_t = mu Delta p_n, within 2%. Without friction Delta p_t = 0. Energy stays
  // conserved, the kinetic energy that friction removes going into heat.
  const double mu = 0.2;
  auto deck = [&](double friction) {
    return std::string(R"(
[run]
title = "oblique impact on a wall"
geometry = "2d"
end_time = 1.0e-6
[sph]
kernel = "wendland-c2"
h_over_dx = 1.5
density = "continuity"
[[material]]
name = "copper"
density = 8930.0
eos = { type = "mie-gruneisen", c0 = 3940.0, s1 = 1.49, gamma0 = 2.0 }
strength = { type = "elastic", shear_modulus = 45.0e9 }
[[body]]
material = "copper"
shape = { type = "rectangle", min = [0.0, 0.0], max = [2.0e-3, 2.0e-3] }
spacing = 1.0e-4
velocity = [50.0, -10.0]
[[boundary]]
type = "wall"
point = [0.0, 0.0]
normal = [0.0, 1.0]
friction = )") +
           std::to_string(friction) + "\n";
  };
  for (const double f : {0.0, mu}) {
    const auto cfg = config::parse_deck(deck(f), "wall.toml");
    const auto run = verification::run(cfg);
    const double m = 8930.0 * 1e-4 * 1e-4;
    const std::vector<double> masses(run.id.size(), m);
    const double n0 = -10.0 * m * static_cast<double>(run.id.size());
    const double t0 = 50.0 * m * static_cast<double>(run.id.size());
    const double dpn = momentum(run, masses, 1) - n0, dpt = momentum(run, masses, 0) - t0;
    std::printf("[measured] wall, friction %.1f: Delta p_n %.4g, Delta p_t %.4g kg m/s, ratio "
                "%.4f, energy error %.2e\n",
                f, dpn, dpt, -dpt / dpn, run.summary.energy_error);
    EXPECT_GT(dpn, 0.5 * -n0); // the wall pushed the block back
    // Coulomb's law within 2% of mu (measured 0.3%, 2026-12); without friction the wall's force
    // is normal and Delta p_t is round-off (measured 7e-16 of the initial 1.8 kg m/s).
    EXPECT_NEAR(-dpt / dpn, f, 0.02 * mu);
    if (f == 0.0) {
      EXPECT_LT(std::abs(dpt), 1e-12 * t0);
    }
    EXPECT_LT(run.summary.energy_error, 1e-4); // measured 7.3e-6 (2026-12); 10x
  }
}
