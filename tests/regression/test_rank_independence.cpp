// The same deck on all ranks of MPI_COMM_WORLD and on one rank alone gives bit-identical
// positions, velocities and internal energies. Run under mpirun with 2, 3 and 4 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <map>

#include "shard/app/simulation.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

std::map<std::int64_t, std::vector<double>> state_by_id(const core::ParticleStore& s) {
  std::map<std::int64_t, std::vector<double>> out;
  const auto D = static_cast<std::size_t>(s.dim());
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    std::vector<double> row(s.x.begin() + static_cast<long>(i * D),
                            s.x.begin() + static_cast<long>((i + 1) * D));
    row.insert(row.end(), s.v.begin() + static_cast<long>(i * D),
               s.v.begin() + static_cast<long>((i + 1) * D));
    row.push_back(s.u[i]);
    row.push_back(s.rho[i]);
    out[s.id[i]] = row;
  }
  return out;
}

void compare_with_single_rank(config::Config cfg, std::int64_t steps) {
  cfg.run.max_steps = steps;
  app::RunOptions opt;
  opt.write_output = false;
  opt.progress = false;
  app::Simulation world(cfg, MPI_COMM_WORLD, opt);
  world.run();
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0)
    return;
  app::Simulation alone(cfg, MPI_COMM_SELF, opt);
  alone.run();
  const auto a = state_by_id(world.store()), b = state_by_id(alone.store());
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [id, row] : a)
    ASSERT_EQ(row, b.at(id)) << "particle " << id;
}

} // namespace

TEST(RankIndependence, Sedov3D) {
  auto cfg = verification::verification_deck("sedov_3d");
  cfg.bodies[0].spacing = 0.03;
  compare_with_single_rank(cfg, 60);
}

TEST(RankIndependence, Noh2DWithXsphAndContinuity) {
  auto cfg = verification::verification_deck("noh_2d");
  cfg.bodies[0].spacing = 0.015;
  cfg.sph.xsph = 0.5;
  cfg.sph.density = config::DensityMethod::continuity;
  cfg.sph.viscosity.balsara = true;
  compare_with_single_rank(cfg, 60);
}
