#pragma once
// Shared helpers of the verification tests: run a deck of inputs/verification, and reduce the
// particle state to radial profiles.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shard/app/simulation.hpp"
#include "shard/config/config.hpp"
#include "shard/core/particle_store.hpp"

namespace shard::verification {

// Two elastic steel boxes of 4 x 4 x 4 particles at rest, [0, 4 mm] and [8 mm, 12 mm] along x,
// 5 spacings apart (no bond, no kernel overlap): two fragments of known mass and centre. The
// [[material]] and [[body]] tables of the output tests.
inline constexpr const char* two_steel_boxes = R"(
[[material]]
name = "steel"
density = 7850.0
eos = { type = "us-up", c0 = 4570.0, s = 1.49, gamma0 = 2.17 }
strength = { type = "elastic", shear_modulus = 80e9 }

[[body]]
material = "steel"
shape = { type = "box", min = [0.0, 0.0, 0.0], max = [4.0e-3, 4.0e-3, 4.0e-3] }
spacing = 1.0e-3

[[body]]
material = "steel"
shape = { type = "box", min = [8.0e-3, 0.0, 0.0], max = [12.0e-3, 4.0e-3, 4.0e-3] }
spacing = 1.0e-3
)";

// OFHC copper with the Johnson-Cook constants of Johnson & Cook (1983) and artificial stress:
// the [[material]] table of the solid tests that need one.
inline constexpr const char* copper_johnson_cook = R"(
[[material]]
name = "copper"
density = 8960.0
eos = { type = "mie-gruneisen", c0 = 3940.0, s1 = 1.489, gamma0 = 2.02, a = 0.47 }
strength = { type = "johnson-cook", shear_modulus = 47.7e9, A = 90e6, B = 292e6, n = 0.31, C = 0.025, m = 1.09, melt_temperature = 1356.0, specific_heat = 383.0 }
artificial_stress = { epsilon = 0.3 }
)";

config::Config verification_deck(const std::string& name); // inputs/verification/<name>.toml
config::Config validation_deck(const std::string& name);   // inputs/validation/<name>.toml

struct Run {
  app::RunSummary summary;
  std::vector<double> r;  // distance from the origin (1D: x)
  std::vector<double> vr; // radial velocity
  std::vector<double> rho, p, h;
  int dim = 0;
  std::vector<std::int64_t> id;
  std::vector<double> x, v;           // dim components per particle
  std::vector<double> sigma_xx;       // S_xx - p (solid runs; -p otherwise)
  std::vector<double> sigma_yy;       // S_yy - p (in 2d-cylindrical: sigma_zz)
  std::vector<double> plastic_strain; // solid runs; 0 otherwise
};

// Run a configuration on MPI_COMM_WORLD without writing output. The run's particles, of every
// rank, are in the result on every rank.
Run run(const config::Config& cfg);

// Run a configuration on MPI_COMM_WORLD step by step, without output: `observe(store, t)` sees
// this rank's particles after the setup and after every step (as the run loop does, the last
// step lands on end_time).
void run_observed(const config::Config& cfg,
                  const std::function<void(const core::ParticleStore&, double)>& observe);

// The rates of the initial state of `cfg` (no step is taken) after `prepare` has set the fields
// of the particles it needs, on MPI_COMM_WORLD; the caller reads them from the simulation's store.
std::unique_ptr<app::Simulation>
rates_of_initial_state(config::Config cfg,
                       const std::function<void(core::ParticleStore&)>& prepare);

// The same with the linear velocity field
// v = L x imposed on every particle (L row-major, the geometry's dimensions used), on
// MPI_COMM_WORLD, for the patch tests; the caller reads the rates from the simulation's store.
std::unique_ptr<app::Simulation> rates_in_linear_field(config::Config cfg, const double (&L)[3][3]);

// Mean of `value` over the particles whose r lies in [lo, hi).
double mean_in(const Run& run, const std::vector<double>& value, double lo, double hi);

// Where `value`, coming from the undisturbed material at large r, first crosses `level`
// (linear interpolation between particles ordered by r): the position of a front running
// towards +r.
double front_position(const Run& run, const std::vector<double>& value, double level);

// The SPH shock radius: the density is averaged in shells of width dr, and the shock is where,
// outside the peak, it falls to half-way between the ambient value rho0 and the peak (linear
// interpolation between shells). The smeared SPH front straddles this point.
double shock_radius_half_height(const Run& run, double dr, double rho0);

} // namespace shard::verification
