// Conservation: in a periodic box (no external force) the total momentum stays at its initial
// value to round-off, and the total energy is conserved by the compatible sums to the time
// integration error.
#include <gtest/gtest.h>

#include <cstdio>

#include "shard/config/deck.hpp"
#include "verification_support.hpp"

using namespace shard;

TEST(Conservation, PeriodicBlastKeepsMomentumAndEnergy) {
  const auto cfg = config::parse_deck(R"(
[run]
title = "periodic 2D blast with a drift"
geometry = "2d"
end_time = 0.05

[sph]
artificial_viscosity = { alpha = 1.0, beta = 2.0, balsara = true }

[[material]]
name = "gas"
density = 1.0
eos = { type = "ideal-gas", gamma = 1.6666666666666667 }

[[body]]
material = "gas"
shape = { type = "rectangle", min = [-0.5, -0.5], max = [0.5, 0.5] }
spacing = 0.01
velocity = [0.3, -0.2]
internal_energy = 1e-3
jitter = 0.1

[[energy_deposit]]
center = [0.1, 0.05]
radius = 0.03
energy = 1.0

[[boundary]]
type = "periodic"
axis = "x"
min = -0.5
max = 0.5

[[boundary]]
type = "periodic"
axis = "y"
min = -0.5
max = 0.5
)",
                                      "periodic_blast.toml");
  const auto run = verification::run(cfg);
  EXPECT_GT(run.summary.steps, 20);
  std::printf("[measured] periodic blast: %lld steps, momentum error %.2e, energy error %.2e\n",
              static_cast<long long>(run.summary.steps), run.summary.momentum_error,
              run.summary.energy_error);
  EXPECT_LT(run.summary.momentum_error, 1e-12); // round-off: measured 4.7e-14 (2026-12)
  EXPECT_LT(run.summary.energy_error, 1e-3);    // time integration: measured 1.9e-4 (2026-12)
}
