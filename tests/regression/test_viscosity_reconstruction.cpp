// Patch test of the viscosity's limited reconstruction: a cold gas block in a homologous
// compression v = L x (L diagonal-block, compatible with the symmetry plane x = 0) has every
// pair approaching, so the plain Monaghan-Gingold viscosity heats every particle; with the
// reconstruction to the pair midpoints (linearly exact gradients, free surfaces and the mirror
// ghosts of the plane included) the heating vanishes to round-off.
#include <gtest/gtest.h>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shard/app/simulation.hpp"
#include "shard/config/deck.hpp"

#include "verification_support.hpp"

using namespace shard;

namespace {

// The largest viscous heating du/dt of the block (W/kg); the gas is cold (u = 0, p = 0), so
// du/dt is the viscosity's alone.
double largest_heating(bool reconstruction) {
  auto cfg = config::parse_deck(std::string(R"(
[run]
title = "viscosity reconstruction patch"
geometry = "3d"
end_time = 1.0
[sph]
density = "continuity"
artificial_viscosity = { reconstruction = ")") +
                                    (reconstruction ? "limited-linear" : "none") + R"(" }
[[material]]
name = "gas"
density = 1.0
eos = { type = "ideal-gas", gamma = 1.6666666666666667 }
[[body]]
material = "gas"
shape = { type = "box", min = [0.0, 0.0, 0.0], max = [0.2, 0.2, 0.2] }
within = { type = "sphere", center = [0.0, 0.1, 0.1], radius = 0.19 }
spacing = 0.02
[[boundary]]
type = "reflecting"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
)",
                                "reconstruction_patch.toml");
  const double L[3][3] = {{-0.5, 0.0, 0.0}, {0.0, -0.3, 0.2}, {0.0, -0.1, -0.4}};
  const auto sim = verification::rates_in_linear_field(cfg, L);
  const auto& s = sim->store();
  double largest = 0.0;
  for (std::size_t i = 0; i < s.n_real(); ++i)
    largest = std::max(largest, std::abs(s.du_dt[i]));
  MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return largest;
}

} // namespace

TEST(ViscosityReconstruction, HomologousCompressionIsNotHeated) {
  const double plain = largest_heating(false);
  const double limited = largest_heating(true);
  std::printf("[measured] homologous compression: largest viscous heating %.3e W/kg plain, "
              "%.3e W/kg with the limited reconstruction\n",
              plain, limited);
  EXPECT_GT(plain, 1e-4);            // measured 1.35e-4 W/kg (2026-12)
  EXPECT_LT(limited, 1e-12 * plain); // round-off: measured 9e-35 W/kg
}
