// Conservation: in a periodic box (no external force) the total momentum stays at its initial
// value to round-off, and the total energy is conserved by the compatible sums to the time
// integration error; in r-z the axial momentum, which the run's summary reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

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

TEST(Conservation, AxisymmetricRunReportsTheAxialMomentum) {
  // The r-z spall problem: a flyer strikes a target between the axis and a frictionless wall at
  // r = 2 mm (whose push is radial). The rings' radial sum m v_r follows the radial motion the
  // impact drives and is no conserved quantity in r-z, so the summary's momentum error is that
  // of the axial momentum alone. That one is conserved to the discretisation's error, not to
  // round-off (1.6e-5 here; which of the r-z terms, the axis or the wall, leaves it is not yet
  // isolated).
  const auto cfg =
      config::load_deck(std::string(SHARD_SOURCE_DIR) + "/inputs/verification/spall_rz.toml");
  const auto run = verification::run(cfg);
  const auto& s = run.summary;
  const double scale = std::max(s.initial.momentum_scale, s.final.momentum_scale);
  const double axial = std::abs(s.final.momentum[1] - s.initial.momentum[1]) / scale;
  const double radial = std::abs(s.final.momentum[0] - s.initial.momentum[0]) / scale;
  std::printf("[measured] r-z spall: %lld steps, axial momentum change %.2e, radial %.2e (of the "
              "momentum scale), momentum error %.2e\n",
              static_cast<long long>(s.steps), axial, radial, s.momentum_error);
  EXPECT_DOUBLE_EQ(s.momentum_error, axial);
  EXPECT_GT(radial, 10.0 * axial); // measured 3.7e-3 and 1.6e-5 (2026-12)
}
