// Seed 001's oblique impacts: the 7.62 mm surrogate at 800 m/s on armour steel at 30 and 75
// degrees obliquity (inputs/benchmarks/ricochet_{30,75}.toml), against the experiments' remainder,
// velocity and rotation. tools/validate only (under mpirun -n 2, about a quarter of an hour each).
#include <gtest/gtest.h>

#include <mpi.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "shard/analysis/body_motion.hpp"
#include "shard/app/simulation.hpp"
#include "shard/config/deck.hpp"

using namespace shard;

namespace {

struct Ricochet {
  double remainder = 0.0;        // the largest piece of the projectile, of its mass
  double speed = 0.0;            // m/s, of that piece
  double along = 0.0;            // m/s, its velocity along the initial flight direction
  double across = 0.0;           // m/s, and across it
  double deflection = 0.0;       // degrees between its velocity and the initial one
  double spin = 0.0;             // rad/s, its angular velocity about its centre of mass
  analysis::BodyContact contact; // of the projectile with the plate
};

Ricochet run_ricochet(int obliquity) {
  const auto cfg =
      config::load_deck(std::string(SHARD_SOURCE_DIR) + "/inputs/benchmarks/ricochet_" +
                        std::to_string(obliquity) + ".toml");
  app::RunOptions options;
  options.write_output = false;
  options.progress = false;
  options.report = false;
  app::Simulation sim(cfg, MPI_COMM_WORLD, options);
  const auto summary = sim.run();
  const auto& v0 = cfg.bodies[0].velocity;
  const double speed0 = std::sqrt(v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]);
  Ricochet r;
  for (const auto& m : summary.material_fragments) {
    if (m.material != cfg.bodies[0].material_index)
      continue;
    const auto& v = m.largest_velocity;
    const auto& w = m.largest_angular_velocity;
    r.remainder = m.largest_mass / m.mass;
    r.speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    r.along = (v[0] * v0[0] + v[1] * v0[1] + v[2] * v0[2]) / speed0;
    r.across = std::sqrt(std::max(0.0, r.speed * r.speed - r.along * r.along));
    r.deflection = std::atan2(r.across, r.along) * 180.0 / std::numbers::pi;
    r.spin = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  }
  r.contact = summary.contacts[0];
  const auto& body = summary.bodies[0].velocity;
  std::printf("[measured] %s: remainder %.3f of the projectile, %.1f m/s (loss %.1f m/s), %.1f m/s "
              "along and %.1f m/s across the flight, deflection %.2f degrees, spin %.0f rad/s; "
              "the whole projectile's centre of mass (%.1f, %.1f, %.1f) m/s; in contact with the "
              "plate from %.2f to %.2f us (%.2f us in all%s); energy error %.2e\n",
              cfg.run.title.c_str(), r.remainder, r.speed, speed0 - r.speed, r.along, r.across,
              r.deflection, r.spin, body[0], body[1], body[2], r.contact.first * 1e6,
              r.contact.last * 1e6, r.contact.duration * 1e6,
              r.contact.last >= summary.time ? ", still at the end" : "", summary.energy_error);
  return r;
}

} // namespace

TEST(RicochetValidation, SeventyFiveDegreesIsAnIntactRicochet) {
  // Experiments: 97% of the mass in the remainder, a velocity loss of 27 m/s; LS-DYNA's SPH lost
  // 160 m/s. Aim: a remainder of at least 90% and a loss within 60 m/s.
  const auto r = run_ricochet(75);
  EXPECT_GE(r.remainder, 0.9);
  EXPECT_LE(800.0 - r.speed, 60.0);
}

TEST(RicochetValidation, ThirtyDegreesBreaksAndRotates) {
  // Experiments: a broken ricochet, the remainder 35-40% of the mass, rotating at 20,000-25,000
  // rad/s and leaving at 150-300 m/s across the impact direction. Aim: a remainder of 25-50% that
  // rotates (at least half the experiments' lower bound).
  const auto r = run_ricochet(30);
  EXPECT_GE(r.remainder, 0.25);
  EXPECT_LE(r.remainder, 0.5);
  EXPECT_GE(r.spin, 10000.0);
}
