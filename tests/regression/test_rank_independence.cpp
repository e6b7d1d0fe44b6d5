// Domain decomposition: the same deck on 1, 2, 3 and 4 ranks gives the same answer to round-off
// (positions, velocities, internal energies, densities and damage agree to 1e-13 relative, 1e-10
// for the spall run, where the flaw activations amplify the round-off), every
// particle is kept exactly once through repartitions and migration, and degenerate
// decompositions (more ranks than particles, ranks without particles) run correctly.
// Run under mpirun with 2, 3 and 4 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>

#include "shard/app/simulation.hpp"
#include "shard/config/deck.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

// The ideal gas of every deck below.
const std::string gas_material = R"(
[[material]]
name = "gas"
density = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
)";

struct Row {
  std::vector<double> x, v;
  double u, rho, m, damage;
  std::vector<double> flaws; // activation strains, for stores with flaws
};

// Every rank's particles, gathered on all ranks, by id.
std::map<std::int64_t, Row> gather_by_id(const core::ParticleStore& s, MPI_Comm comm) {
  const auto D = static_cast<std::size_t>(s.dim());
  const auto F = static_cast<std::size_t>(s.max_flaws());
  const std::size_t width = 2 * D + 5 + F;
  std::vector<double> mine;
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    mine.push_back(static_cast<double>(s.id[i]));
    for (std::size_t d = 0; d < D; ++d)
      mine.push_back(s.x[i * D + d]);
    for (std::size_t d = 0; d < D; ++d)
      mine.push_back(s.v[i * D + d]);
    mine.insert(mine.end(), {s.u[i], s.rho[i], s.m[i], s.solid() ? s.damage[i] : 0.0});
    for (std::size_t k = 0; k < F; ++k)
      mine.push_back(s.flaw_strain[i * F + k]);
  }
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(static_cast<std::size_t>(size)), displs(static_cast<std::size_t>(size));
  const int n = static_cast<int>(mine.size());
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int q = 0; q < size; ++q) {
    displs[static_cast<std::size_t>(q)] = total;
    total += counts[static_cast<std::size_t>(q)];
  }
  std::vector<double> all(static_cast<std::size_t>(total));
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
                 comm);
  std::map<std::int64_t, Row> out;
  for (std::size_t k = 0; k + width <= all.size(); k += width) {
    const auto id = static_cast<std::int64_t>(all[k]);
    EXPECT_EQ(out.count(id), 0u) << "particle " << id << " is on two ranks";
    Row r;
    r.x.assign(all.begin() + static_cast<long>(k + 1), all.begin() + static_cast<long>(k + 1 + D));
    r.v.assign(all.begin() + static_cast<long>(k + 1 + D),
               all.begin() + static_cast<long>(k + 1 + 2 * D));
    r.u = all[k + 1 + 2 * D];
    r.rho = all[k + 2 + 2 * D];
    r.m = all[k + 3 + 2 * D];
    r.damage = all[k + 4 + 2 * D];
    r.flaws.assign(all.begin() + static_cast<long>(k + 5 + 2 * D),
                   all.begin() + static_cast<long>(k + width));
    out[id] = r;
  }
  return out;
}

double max_abs(const std::map<std::int64_t, Row>& rows, double Row::*f) {
  double s = 0.0;
  for (const auto& [id, r] : rows)
    s = std::max(s, std::abs(r.*f));
  return s;
}

// The one-rank reference of the running test: the file SHARD_RANK_REFERENCE_DIR/<test>.ref
// when that variable names a folder. ctest's rank_independence_reference writes these files on
// one rank; rank_independence_npN reads them, so that the reference is computed once and not,
// on rank 0 alone while the other ranks wait, once per rank count.
std::string reference_file() {
  const char* dir = std::getenv("SHARD_RANK_REFERENCE_DIR");
  if (dir == nullptr || *dir == '\0')
    return {};
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(dir) + "/" + info->test_suite_name() + "." + info->name() + ".ref";
}

// The rows and the step count of a reference file: a count of rows, then per row the id, the
// sizes of x, v and the flaws and the values; the step count last.
void write_reference(const std::string& path, const std::map<std::int64_t, Row>& rows,
                     std::int64_t steps) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr) << "cannot write " << path;
  auto put = [&](const void* p, std::size_t bytes) { std::fwrite(p, 1, bytes, f); };
  const auto n = static_cast<std::int64_t>(rows.size());
  put(&n, sizeof n);
  for (const auto& [id, r] : rows) {
    const std::int64_t sizes[3] = {static_cast<std::int64_t>(r.x.size()),
                                   static_cast<std::int64_t>(r.v.size()),
                                   static_cast<std::int64_t>(r.flaws.size())};
    put(&id, sizeof id);
    put(sizes, sizeof sizes);
    put(r.x.data(), r.x.size() * sizeof(double));
    put(r.v.data(), r.v.size() * sizeof(double));
    const double scalars[4] = {r.u, r.rho, r.m, r.damage};
    put(scalars, sizeof scalars);
    put(r.flaws.data(), r.flaws.size() * sizeof(double));
  }
  put(&steps, sizeof steps);
  ASSERT_EQ(std::fclose(f), 0) << "cannot write " << path;
}

// Reads a reference file; false when there is none.
bool read_reference(const std::string& path, std::map<std::int64_t, Row>& rows,
                    std::int64_t& steps) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr)
    return false;
  bool ok = true;
  auto get = [&](void* p, std::size_t bytes) { ok = ok && std::fread(p, 1, bytes, f) == bytes; };
  std::int64_t n = 0;
  get(&n, sizeof n);
  for (std::int64_t k = 0; ok && k < n; ++k) {
    std::int64_t id = 0, sizes[3] = {};
    get(&id, sizeof id);
    get(sizes, sizeof sizes);
    if (!ok || sizes[0] > 3 || sizes[1] > 3 || sizes[2] < 0 || sizes[2] > 1000)
      break;
    Row r;
    r.x.resize(static_cast<std::size_t>(sizes[0]));
    r.v.resize(static_cast<std::size_t>(sizes[1]));
    r.flaws.resize(static_cast<std::size_t>(sizes[2]));
    get(r.x.data(), r.x.size() * sizeof(double));
    get(r.v.data(), r.v.size() * sizeof(double));
    double scalars[4] = {};
    get(scalars, sizeof scalars);
    r.u = scalars[0];
    r.rho = scalars[1];
    r.m = scalars[2];
    r.damage = scalars[3];
    get(r.flaws.data(), r.flaws.size() * sizeof(double));
    rows[id] = r;
  }
  get(&steps, sizeof steps);
  std::fclose(f);
  EXPECT_TRUE(ok && static_cast<std::int64_t>(rows.size()) == n) << "damaged reference " << path;
  return ok;
}

void compare_with_single_rank(config::Config cfg, std::int64_t steps, double tolerance) {
  cfg.run.max_steps = steps;
  app::RunOptions opt;
  opt.write_output = false;
  opt.progress = false;
  opt.report = false;
  app::Simulation world(cfg, MPI_COMM_WORLD, opt);
  const auto summary = world.run();
  const auto a = gather_by_id(world.store(), MPI_COMM_WORLD);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string file = reference_file();
  if (size == 1 && !file.empty()) { // this run is the reference
    write_reference(file, a, summary.steps);
    return;
  }
  if (rank != 0)
    return;
  std::map<std::int64_t, Row> b;
  std::int64_t single_steps = 0;
  if (file.empty() || !read_reference(file, b, single_steps)) {
    app::Simulation alone(cfg, MPI_COMM_SELF, opt);
    single_steps = alone.run().steps;
    b = gather_by_id(alone.store(), MPI_COMM_SELF);
  }
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(summary.steps, single_steps);
  double xscale = 0.0, vscale = 0.0;
  for (const auto& [id, r] : b) {
    for (double c : r.x)
      xscale = std::max(xscale, std::abs(c));
    for (double c : r.v)
      vscale = std::max(vscale, std::abs(c));
  }
  const double uscale = max_abs(b, &Row::u), rscale = max_abs(b, &Row::rho);
  const double damage_max = max_abs(b, &Row::damage);
  double ex = 0.0, ev = 0.0, eu = 0.0, er = 0.0, ed = 0.0;
  std::int64_t flaws_differ = 0;
  for (const auto& [id, r] : a) {
    const Row& s = b.at(id);
    ed = std::max(ed, std::abs(r.damage - s.damage));
    flaws_differ += r.flaws != s.flaws ? 1 : 0;
    for (std::size_t d = 0; d < r.x.size(); ++d) {
      ex = std::max(ex, std::abs(r.x[d] - s.x[d]) / xscale);
      ev = std::max(ev, std::abs(r.v[d] - s.v[d]) / vscale);
    }
    eu = std::max(eu, std::abs(r.u - s.u) / uscale);
    er = std::max(er, std::abs(r.rho - s.rho) / rscale);
  }
  std::printf("[measured] %s on %d ranks vs 1 after %lld steps: max relative difference x %.2e, "
              "v %.2e, u %.2e, rho %.2e; damage %.2e (largest damage %.3f); particles with other "
              "flaws %lld\n",
              cfg.run.title.c_str(), size, static_cast<long long>(steps), ex, ev, eu, er, ed,
              damage_max, static_cast<long long>(flaws_differ));
  EXPECT_EQ(flaws_differ, 0);
  EXPECT_LT(ed, tolerance);
  EXPECT_LT(ex, tolerance);
  EXPECT_LT(ev, tolerance);
  EXPECT_LT(eu, tolerance);
  EXPECT_LT(er, tolerance);
}

// The agreement of the other runs, relative to each field's largest value: measured at most
// 7e-15 on 2, 3 and 4 ranks (the order of the halo and ghost sums), so 1e-13.
constexpr double round_off = 1e-13;

} // namespace

TEST(RankIndependence, SpallRZWithCagnouxGlennDamage) {
  // Through the onset and growth of the damage and the separation of the spall layer.
  // Measured up to 1.6e-11 (damage) and 6e-12 (v) on 3 and 4 ranks: the flaw activations
  // amplify the round-off of the summation order.
  compare_with_single_rank(verification::verification_deck("spall_rz"), 420, 1e-10);
}

TEST(RankIndependence, GradyKippFlawsAndDamage3D) {
  // A 3D bar pulled apart (the Grady-Kipp bar in 3D, a 12 x 4 x 4 lattice): the SPHSF flaws
  // are the same on every rank count, and so is the damage.
  auto cfg = verification::verification_deck("grady_kipp_bar");
  cfg.run.geometry = config::Geometry::three_d;
  cfg.bodies[0].shape.type = config::ShapeType::box;
  cfg.bodies[0].shape.min = {0.0, 0.0, 0.0};
  cfg.bodies[0].shape.max = {6e-3, 2e-3, 2e-3};
  cfg.bodies[0].spacing = 5e-4;
  cfg.bodies[0].expansion->rate = 5e4;
  cfg.bodies[0].expansion->center = {3e-3, 1e-3, 1e-3};
  cfg.boundaries.clear();
  cfg.run.title = "Grady-Kipp bar in 3D";
  // The first flaw of a (0.5 mm)^3 particle near a strain of 1e-4, as in the 1D deck.
  auto& flaws = std::get<config::GradyKippParameters>(cfg.materials[0].damage.model);
  flaws.weibull_k = 8e15;
  flaws.flaw_density = 1e18;
  flaws.max_flaws = 50;
  compare_with_single_rank(cfg, 60, round_off);
}

TEST(RankIndependence, Sedov3D) {
  auto cfg = verification::verification_deck("sedov_3d");
  cfg.bodies[0].spacing = 0.03;
  compare_with_single_rank(cfg, 100, round_off);
}

TEST(RankIndependence, Noh2DWithXsphAndContinuity) {
  auto cfg = verification::verification_deck("noh_2d");
  cfg.bodies[0].spacing = 0.015;
  cfg.sph.xsph = 0.5;
  cfg.sph.density = config::DensityMethod::continuity;
  cfg.sph.viscosity.balsara = true;
  compare_with_single_rank(cfg, 100, round_off);
}

// The spherical Noh octant with the viscosity's limited reconstruction: the velocity gradients
// of the halo and of the mirror ghosts at the three symmetry planes enter every pair.
TEST(RankIndependence, Noh3DWithLimitedReconstruction) {
  auto cfg = verification::verification_deck("noh_3d");
  ASSERT_TRUE(cfg.sph.viscosity.limited_reconstruction);
  cfg.bodies[0].spacing = 0.05;
  compare_with_single_rank(cfg, 60, round_off);
}

// A 3D impact with strength: a Johnson-Cook copper hemisphere (the y >= 0 half of a sphere, cut
// at the symmetry plane y = 0) hits an elastic-plastic steel plate lying on a rigid wall with
// friction, with the kernel-gradient correction, artificial stress and the symmetry plane: every
// solid-mechanics field crosses the rank boundaries.
static config::Config impact3d(const std::string& extra) {
  return config::parse_deck(std::string(R"(
[run]
title = "3D elastic-plastic impact"
geometry = "3d"
end_time = 1.0

[sph]
kernel = "wendland-c2"
h_over_dx = 1.5
density = "continuity"
gradient_correction = true

)") + verification::copper_johnson_cook +
                                R"(

[[material]]
name = "steel"
density = 7850.0
eos = { type = "us-up", c0 = 4570.0, s = 1.49, gamma0 = 1.93 }
strength = { type = "elastic-plastic", shear_modulus = 80e9, yield_stress = 1.0e9 }

[[body]]
material = "copper"
shape = { type = "box", min = [-2.0e-3, 0.0, 1.1e-3], max = [2.0e-3, 2.0e-3, 5.1e-3] }
within = { type = "sphere", center = [0.0, 0.0, 3.1e-3], radius = 2.0e-3 }
spacing = 4.0e-4
velocity = [30.0, 0.0, -500.0]

[[body]]
material = "steel"
shape = { type = "box", min = [-4.0e-3, 0.0, 0.0], max = [4.0e-3, 4.0e-3, 1.0e-3] }
spacing = 4.0e-4

[[boundary]]
type = "wall"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
friction = 0.3

[[boundary]]
type = "symmetry"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
)" + extra,
                            "impact3d.toml");
}

TEST(RankIndependence, ElasticPlasticImpact3D) {
  compare_with_single_rank(impact3d(""), 100, round_off);
}

// The same with penalty contact and friction between the sphere and the plate: the contact
// normals of halo and mirror ghosts take part.
TEST(RankIndependence, ElasticPlasticImpact3DWithContact) {
  auto cfg = impact3d("\n[contact]\nfriction = 0.2\n");
  cfg.run.title = "3D elastic-plastic impact with contact";
  compare_with_single_rank(cfg, 100, round_off);
}

TEST(RankIndependence, PeriodicBoxAcrossRanks) {
  auto cfg = config::parse_deck(std::string(R"(
[run]
title = "periodic 3D blast"
geometry = "3d"
end_time = 1.0

)") + gas_material + R"(

[[body]]
material = "gas"
shape = { type = "box", min = [0.0, 0.0, 0.0], max = [1.0, 1.0, 1.0] }
spacing = 0.0625
velocity = [0.5, 0.25, 0.0]
internal_energy = 1.0
jitter = 0.1

[[energy_deposit]]
center = [0.9, 0.1, 0.5]
radius = 0.15
energy = 1.0

[[boundary]]
type = "periodic"
axis = "x"
min = 0.0
max = 1.0

[[boundary]]
type = "periodic"
axis = "y"
min = 0.0
max = 1.0

[[boundary]]
type = "reflecting"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[boundary]]
type = "reflecting"
point = [0.0, 0.0, 1.0]
normal = [0.0, 0.0, -1.0]
)",
                                "periodic.toml");
  compare_with_single_rank(cfg, 60, round_off);
}

// A periodic shear flow, v_x = sin(2 pi y): each rank's particles are smeared along x across
// the box, halos grow and the domain repartitions and migrates particles. Every particle must
// survive exactly once, with mass and momentum unchanged.
TEST(RankIndependence, MigrationKeepsEveryParticleOnce) {
  auto cfg = config::parse_deck(std::string(R"(
[run]
title = "periodic shear"
geometry = "2d"
end_time = 3.0

)") + gas_material + R"(

[[body]]
material = "gas"
shape = { type = "rectangle", min = [0.0, 0.0], max = [1.0, 1.0] }
spacing = 0.025
internal_energy = 0.1

[[boundary]]
type = "periodic"
axis = "x"
min = 0.0
max = 1.0

[[boundary]]
type = "periodic"
axis = "y"
min = 0.0
max = 1.0
)",
                                "shear.toml");
  app::RunOptions opt;
  opt.write_output = false;
  opt.progress = false;
  opt.report = false;
  app::Simulation sim(cfg, MPI_COMM_WORLD, opt);
  auto& s = sim.mutable_store();
  for (std::size_t i = 0; i < s.n_real(); ++i)
    s.v[2 * i] = std::sin(2.0 * std::numbers::pi * s.x[2 * i + 1]);
  const auto before = gather_by_id(sim.store(), MPI_COMM_WORLD);
  const auto summary = sim.run();
  const auto after = gather_by_id(sim.store(), MPI_COMM_WORLD);
  ASSERT_EQ(before.size(), after.size());
  double m0 = 0, m1 = 0, p0[2] = {0, 0}, p1[2] = {0, 0}, scale = 0;
  for (const auto& [id, r] : before) {
    ASSERT_EQ(after.count(id), 1u) << "particle " << id << " lost";
    m0 += r.m;
    for (int d = 0; d < 2; ++d)
      p0[d] += r.m * r.v[static_cast<std::size_t>(d)];
    scale += r.m * std::hypot(r.v[0], r.v[1]);
  }
  for (const auto& [id, r] : after) {
    m1 += r.m;
    for (int d = 0; d < 2; ++d)
      p1[d] += r.m * r.v[static_cast<std::size_t>(d)];
  }
  EXPECT_NEAR(m1, m0, 1e-13 * m0);
  EXPECT_LT(std::hypot(p1[0] - p0[0], p1[1] - p0[1]) / scale, 1e-12);
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  // On two ranks METIS may cut along the flow, which then never mixes the parts.
  if (size > 2) {
    EXPECT_GE(summary.repartitions, 2) << "the shear should force repartitions";
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("[measured] periodic shear on %d ranks: %zu particles kept, %lld steps, "
                "%ld repartitions, %ld list builds, mass error %.1e, momentum error %.1e\n",
                size, after.size(), static_cast<long long>(summary.steps), summary.repartitions,
                summary.neighbour_builds, std::abs(m1 - m0) / m0,
                std::hypot(p1[0] - p0[0], p1[1] - p0[1]) / scale);
}

// More ranks than particles: some ranks own nothing, the run must still be correct.
TEST(RankIndependence, TinyProblemWithEmptyRanks) {
  auto cfg = config::parse_deck(std::string(R"(
[run]
title = "three particles"
geometry = "1d"
end_time = 0.05

)") + gas_material + R"(

[[body]]
material = "gas"
shape = { type = "segment", min = [0.0], max = [0.3] }
spacing = 0.1
velocity = [1.0]
internal_energy = 1.0
)",
                                "tiny.toml");
  compare_with_single_rank(cfg, 20, round_off);
}

TEST(RankIndependence, FreeSurfaceProbeRecord) {
  // A plastic disk on a friction wall with a 0.3 mm probe spot at its bottom: the probe's
  // record on several ranks is the one-rank record to round-off (each particle's terms are
  // summed in id order, whatever rank holds it).
  const std::string text = R"(
[run]
title = "probe: plastic disk on a wall"
geometry = "2d"
end_time = 1.0e-6
max_steps = 150

[sph]
kernel = "wendland-c2"
h_over_dx = 1.5
density = "continuity"
)" + std::string(verification::copper_johnson_cook) +
                           R"(
[[body]]
material = "copper"
shape = { type = "disk", center = [0.0, 1.6e-3], radius = 1.5e-3 }
spacing = 1.0e-4
velocity = [50.0, -300.0]

[[boundary]]
type = "wall"
point = [0.0, 0.0]
normal = [0.0, 1.0]
friction = 0.2

[[probe]]
name = "spot"
point = [0.0, 1.0e-4]
direction = [0.0, -1.0]
radius = 3.0e-4
)";
  const auto cfg = config::parse_deck(text, "probe.toml");
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1)
    GTEST_SKIP() << "compares several ranks with one";
  app::RunOptions opt;
  opt.write_output = false;
  opt.progress = false;
  opt.report = false;
  app::Simulation world(cfg, MPI_COMM_WORLD, opt);
  world.run();
  if (rank != 0)
    return;
  app::Simulation alone(cfg, MPI_COMM_SELF, opt);
  alone.run();
  const auto& a = world.probe_records().at(0);
  const auto& b = alone.probe_records().at(0);
  ASSERT_EQ(a.size(), b.size());
  double dv = 0.0, dx = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].step, b[k].step);
    dv = std::max(dv, std::abs(a[k].velocity - b[k].velocity) / 300.0);
    dx = std::max(dx, std::abs(a[k].position - b[k].position) / 3e-3);
  }
  std::printf("[measured] probe record on %d ranks vs 1, %zu samples: largest difference of the "
              "velocity %.1e (of 300 m/s), of the position %.1e (of 3 mm)\n",
              size, a.size(), dv, dx);
  EXPECT_LT(dv, round_off);
  EXPECT_LT(dx, round_off);
}
