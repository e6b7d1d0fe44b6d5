// shard-bench: times the phases of a step on a fixed problem and prints particle-steps per
// second per core. Two cases: the 3D Sedov blast (ideal gas) on an n^3 lattice, and a 3D
// elastic-plastic impact (a Johnson-Cook copper block hitting a rigid wall at 200 m/s, with
// continuity density); both write a dump at the first and the last step.

#include <CLI/CLI.hpp>
#include <cstdio>

#include "shard/app/simulation.hpp"
#include "shard/config/deck.hpp"
#include "shard/parallel/collectives.hpp"
#include "shard/parallel/mpi_environment.hpp"

namespace {

// The [run], [output] and [sph] tables both cases share.
std::string common_tables(const std::string& title, int n, int steps, const std::string& kernel,
                          double eta, const std::string& dir) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"([run]
title = "shard-bench: 3D %s, %d^3 particles"
geometry = "3d"
end_time = 1.0
max_steps = %d

[output]
dir = "%s"

[sph]
kernel = "%s"
h_over_dx = %g
)",
                title.c_str(), n, steps, dir.c_str(), kernel.c_str(), eta);
  return buf;
}

std::string sedov_deck(int n, int steps, const std::string& kernel, double eta,
                       const std::string& dir) {
  const double dx = 1.0 / n;
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(
[[material]]
name = "gas"
density = 1.0
eos = { type = "ideal-gas", gamma = 1.6666666666666667 }

[[body]]
material = "gas"
shape = { type = "box", min = [-0.5, -0.5, -0.5], max = [0.5, 0.5, 0.5] }
spacing = %.17g
internal_energy = 1e-6

[[energy_deposit]]
center = [0.0, 0.0, 0.0]
radius = %.17g
energy = 1.0
)",
                dx, 2.0 * dx);
  return common_tables("Sedov", n, steps, kernel, eta, dir) + buf;
}

std::string johnson_cook_deck(int n, int steps, const std::string& kernel, double eta,
                              const std::string& dir) {
  const double dx = 1.0e-2 / n;
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"(density = "continuity"
artificial_viscosity = { alpha = 0.5, beta = 1.0 }

[[material]]
name = "copper"
density = 8960.0
eos = { type = "mie-gruneisen", c0 = 3940.0, s1 = 1.489, gamma0 = 2.02, a = 0.47 }
strength = { type = "johnson-cook", shear_modulus = 47.7e9, A = 90e6, B = 292e6, n = 0.31, C = 0.025, m = 1.09, melt_temperature = 1356.0, specific_heat = 383.0 }

[[body]]
material = "copper"
shape = { type = "box", min = [-5e-3, -5e-3, 0.0], max = [5e-3, 5e-3, 1e-2] }
spacing = %.17g
velocity = [0.0, 0.0, -200.0]

[[boundary]]
type = "wall"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)",
                dx);
  return common_tables("Johnson-Cook impact", n, steps, kernel, eta, dir) + buf;
}

} // namespace

int main(int argc, char** argv) {
  const shard::parallel::MpiEnvironment mpi(argc, argv);
  const int rank = shard::parallel::rank(mpi.world()), size = shard::parallel::size(mpi.world());
  CLI::App app{"shard-bench: phase timings of a fixed 3D problem", "shard-bench"};
  int n = 50, steps = 20;
  double eta = 0.0;
  std::string problem = "sedov";
  std::string kernel = "cubic-spline";
  std::string dir = "shard-bench-out";
  app.add_option("-n,--lattice", n, "particles per side")->check(CLI::Range(4, 400));
  app.add_option("-s,--steps", steps, "steps")->check(CLI::Range(1, 100000));
  app.add_option("-k,--kernel", kernel, "kernel");
  app.add_option("--h-over-dx", eta, "h over dx (default 1.3 sedov, 1.2 johnson-cook)");
  app.add_option("-c,--case", problem, "sedov (ideal gas) or johnson-cook (elastic-plastic)")
      ->check(CLI::IsMember({"sedov", "johnson-cook"}));
  app.add_option("-o,--output", dir, "directory for the two dumps (first and last step)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  int code = 0;
  try {
    const bool sedov = problem == "sedov";
    if (eta <= 0.0)
      eta = sedov ? 1.3 : 1.2;
    auto cfg = shard::config::parse_deck(sedov ? sedov_deck(n, steps, kernel, eta, dir)
                                               : johnson_cook_deck(n, steps, kernel, eta, dir),
                                         "shard-bench.toml");
    shard::app::RunOptions opt;
    opt.progress = false;
    opt.force = true;
    shard::app::Simulation sim(std::move(cfg), mpi.world(), opt);
    const auto s = sim.run();
    double local[2] = {static_cast<double>(sim.store().n_real()), 0.0};
    for (std::size_t i = 0; i < sim.store().n_real(); ++i)
      local[1] += sim.store().neighbours[i];
    shard::parallel::sum_in_place(mpi.world(), local, 2);
    const double np = local[0], nb = local[1];
    if (rank == 0) {
      const auto& p = s.phases;
      std::printf("shard-bench: 3D %s %d^3 = %.0f particles, %lld steps, %d rank(s), %s, "
                  "h/dx %.2f, mean neighbours %.1f\n",
                  sedov ? "Sedov" : "Johnson-Cook impact", n, np, static_cast<long long>(s.steps),
                  size, kernel.c_str(), eta, nb / np);
      std::printf("  wall %.3f s, %.4e particle-steps/s, %.4e particle-steps/s/core\n",
                  s.wall_seconds, s.particle_steps_per_second, s.particle_steps_per_second / size);
      const double tot = p.total();
      auto line = [&](const char* name, double v) {
        std::printf("  %-14s %8.3f s  %5.1f%%  %.3f us/particle-step\n", name, v,
                    tot > 0 ? 100 * v / tot : 0.0, 1e6 * v / (np * s.steps) * size);
      };
      line("neighbours", p.neighbours);
      line("density", p.density);
      line("eos", p.eos);
      line("forces", p.forces);
      line("update", p.update);
      line("communication", p.communication);
      line("io", s.io_seconds);
      line("  (partition)", p.partition);
      std::printf("  %ld neighbour-list builds, %ld repartitions\n", s.neighbour_builds,
                  s.repartitions);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shard-bench: %s\n", e.what());
    code = 1;
  }
  return code;
}
