// shard: run an SPH deck, `mpirun -n N shard deck.toml`.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>

#include "shard/app/simulation.hpp"
#include "shard/config/deck.hpp"
#include "shard/integrate/state_check.hpp"
#include "shard/version.hpp"

namespace {

// Exit codes: 0 success, 1 unexpected error, 2 bad input (deck, paths), 3 physics failure.
constexpr int exit_bad_input = 2;
constexpr int exit_physics = 3;

int run(int argc, char** argv, int rank) {
  CLI::App app{"Shard: SPH hydrocode for high-velocity impact, spall and brittle fracture.\n"
               "Run a deck with `mpirun -n N shard deck.toml`.",
               "shard"};
  std::string deck;
  bool check = false, force = false, quiet = false, version = false;
  app.add_option("deck", deck, "input deck (TOML)");
  app.add_flag("--check", check, "validate the deck and exit (0 valid, 2 invalid)");
  app.add_flag("--force", force, "write into an output directory that holds an earlier run");
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  app.add_flag("--version", version, "print the version and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, rank == 0 ? std::cout : std::cerr, std::cerr);
    return code == 0 ? 0 : exit_bad_input;
  }
  if (version) {
    if (rank == 0)
      std::cout << "shard " << shard::version_string << " (" << shard::git_describe << ")\n";
    return 0;
  }
  if (deck.empty()) {
    if (rank == 0)
      std::cerr << "shard: no deck given (see shard --help)\n";
    return exit_bad_input;
  }
  shard::config::Config cfg;
  try {
    cfg = shard::config::load_deck(deck);
  } catch (const shard::config::DeckError& e) {
    if (rank == 0)
      std::cerr << e.what() << "\n";
    return exit_bad_input;
  }
  if (check) {
    if (rank == 0)
      std::cout << deck << ": OK (" << cfg.materials.size() << " material(s), " << cfg.bodies.size()
                << " body(ies), " << cfg.boundaries.size() << " boundary(ies))\n";
    return 0;
  }
  shard::app::RunOptions opt;
  opt.force = force;
  opt.progress = !quiet;
  try {
    shard::app::Simulation sim(std::move(cfg), MPI_COMM_WORLD, opt);
    sim.run();
  } catch (const shard::integrate::PhysicsFailure& e) {
    if (rank == 0)
      std::cerr << deck << ": run stopped: " << e.what() << "\n";
    return exit_physics;
  } catch (const shard::app::InputError& e) {
    if (rank == 0)
      std::cerr << deck << ": " << e.what() << "\n";
    return exit_bad_input;
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int code = 1;
  try {
    code = run(argc, argv, rank);
  } catch (const std::exception& e) {
    std::cerr << "shard: error: " << e.what() << "\n";
    code = 1;
  }
  if (code != 0 && code != 1) {
    MPI_Finalize();
    return code;
  }
  if (code == 1)
    MPI_Abort(MPI_COMM_WORLD, 1);
  MPI_Finalize();
  return 0;
}
