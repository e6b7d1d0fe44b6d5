// Colliding rubber rings (Gray, Monaghan & Swift 2001): two elastic rings collide, flatten and
// bounce apart. With artificial stress they must come out whole: each ring one connected piece
// (particles linked when closer than 1.5 dx), no particle pair closer than 0.5 dx (no
// clumping), moving apart, with the total energy conserved. Without artificial stress the same
// run shows the tensile instability: the rings tear and clump, which the test records (more than
// one piece per ring, pairs closer than 0.5 dx), so that a change that hides the instability is
// noticed too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "shard/setup/problem_setup.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

struct RingReport {
  int pieces[2] = {0, 0};    // connected pieces of each ring
  double min_spacing = 0.0;  // smallest pair distance, any two particles
  double vx[2] = {0.0, 0.0}; // mean x velocity of each ring
  double gap = 0.0;          // smallest distance between the rings
};

int find(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return static_cast<int>(i);
}

// Ring 0 holds the ids below `split` (the first [[body]]).
RingReport examine(const verification::Run& run, std::int64_t split, double dx) {
  const std::size_t n = run.id.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  RingReport out;
  out.min_spacing = out.gap = 1e300;
  auto ring = [&](std::size_t i) { return run.id[i] < split ? 0 : 1; };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double ddx = run.x[2 * i] - run.x[2 * j], ddy = run.x[2 * i + 1] - run.x[2 * j + 1];
      const double r = std::hypot(ddx, ddy);
      out.min_spacing = std::min(out.min_spacing, r);
      if (ring(i) != ring(j))
        out.gap = std::min(out.gap, r);
      else if (r < 1.5 * dx)
        parent[static_cast<std::size_t>(find(parent, i))] =
            static_cast<std::size_t>(find(parent, j));
    }
  int count[2] = {0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<std::size_t>(find(parent, i)) == i)
      ++out.pieces[ring(i)];
    out.vx[ring(i)] += run.v[2 * i];
    ++count[ring(i)];
  }
  for (int k = 0; k < 2; ++k)
    out.vx[k] /= count[k];
  return out;
}

// Ids follow the [[body]] order: the first ring's particles are those left of x = 0 at setup.
std::int64_t first_ring_size(const config::Config& cfg) {
  core::ParticleStore s(2);
  setup::build_particles(cfg, s);
  std::int64_t n = 0;
  for (std::size_t i = 0; i < s.n_real(); ++i)
    n += s.x[2 * i] < 0.0 ? 1 : 0;
  return n;
}

} // namespace

TEST(RubberRings, ArtificialStressKeepsThemWhole) {
  const auto cfg = verification::verification_deck("rubber_rings");
  const double dx = cfg.bodies[0].spacing;
  const auto run = verification::run(cfg);
  const auto r = examine(run, first_ring_size(cfg), dx);
  std::printf("[measured] rubber_rings (artificial stress): pieces %d + %d, min spacing %.2f dx, "
              "ring velocities %.2f / %.2f m/s (initially +-7.52), gap %.2f dx, energy error "
              "%.2e\n",
              r.pieces[0], r.pieces[1], r.min_spacing / dx, r.vx[0], r.vx[1], r.gap / dx,
              run.summary.energy_error);
  EXPECT_EQ(r.pieces[0], 1);
  EXPECT_EQ(r.pieces[1], 1);
  EXPECT_GT(r.min_spacing, 0.5 * dx);
  EXPECT_LT(r.vx[0], 0.0); // bounced: the left ring now moves left
  EXPECT_GT(r.vx[1], 0.0);
  EXPECT_GT(r.gap, 2.0 * dx);
  EXPECT_LT(run.summary.energy_error, 3e-5); // measured 2.6e-6 (2026-12); 10x
}

TEST(RubberRings, WithoutArtificialStressTheyTear) {
  auto cfg = verification::verification_deck("rubber_rings");
  const double dx = cfg.bodies[0].spacing;
  cfg.materials[0].artificial_stress.epsilon = 0.0;
  const auto run = verification::run(cfg);
  const auto r = examine(run, first_ring_size(cfg), dx);
  std::printf("[measured] rubber_rings (no artificial stress): pieces %d + %d, min spacing "
              "%.2f dx, energy error %.2e\n",
              r.pieces[0], r.pieces[1], r.min_spacing / dx, run.summary.energy_error);
  EXPECT_GT(r.pieces[0] + r.pieces[1], 2);
  EXPECT_LT(r.min_spacing, 0.5 * dx);        // clumped: measured 0.29 dx (2026-12)
  EXPECT_LT(run.summary.energy_error, 5e-5); // measured 3.1e-6 (2026-12); 10x
}
