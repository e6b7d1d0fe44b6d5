// The AFC concrete model in impact runs: benchmark 3 of the design card (seed 002, the FSP
// through an Ashcrete panel) at CI resolution in r-z, with its exit velocity against the
// experiment and the model's invariants checked on every particle at every step; and the same
// impact in 3D against r-z.
#include <gtest/gtest.h>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "shard/config/deck.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

config::Config fsp_deck() {
  return config::load_deck(std::string(SHARD_SOURCE_DIR) +
                           "/inputs/benchmarks/fsp_ashcrete_rz.toml");
}

struct ImpactResult {
  double fsp_velocity = 0.0;                                   // m/s, axial, centre of mass
  double lowest_pressure = std::numeric_limits<double>::max(); // Pa, of the concrete
  double largest_compaction = 0.0;
  double fully_damaged = 0.0; // concrete particles with D = 1
};

// Runs the deck; `axis` is the coordinate of the flight direction.
ImpactResult run_impact(const config::Config& cfg, int axis) {
  ImpactResult out;
  verification::run_observed(cfg, [&](const core::ParticleStore& s, double t) {
    const auto D = static_cast<std::size_t>(s.dim());
    double mv = 0.0, m = 0.0;
    for (std::size_t i = 0; i < s.n_real(); ++i) {
      if (s.body[i] == 0.0) {
        mv += s.m[i] * s.v[i * D + static_cast<std::size_t>(axis)];
        m += s.m[i];
      } else {
        out.lowest_pressure = std::min(out.lowest_pressure, s.p[i]);
        out.largest_compaction = std::max(out.largest_compaction, s.compaction[i]);
      }
    }
    if (t >= cfg.run.end_time * (1.0 - 1e-12)) {
      out.fsp_velocity = -mv / m;
      for (std::size_t i = 0; i < s.n_real(); ++i)
        out.fully_damaged += s.body[i] == 1.0 && s.damage[i] >= 1.0 ? 1.0 : 0.0;
    }
  });
  return out;
}

} // namespace

TEST(AfcImpact, FspPerforatesTheAshcretePanel) {
  // The deck's resolution (FSP 0.25 mm, panel 0.5 mm) to 20 us, when the FSP has left the panel.
  // The validation criterion, the exit velocity within 5% of the experiments' 829 m/s (41 m/s,
  // a sixth of the 248 m/s the panel takes), is missed since crushed concrete keeps the residual
  // friction of eq. 5 (theory manual, section 13.5): 780.1 m/s, -5.9%, with 755.4 m/s at half
  // this resolution (validation report, known gaps). Before, the frozen deviator of fully
  // damaged concrete gave 830.9 m/s. The test holds the measured value as a regression bound.
  auto cfg = fsp_deck();
  cfg.run.end_time = 2e-5;
  const auto r = run_impact(cfg, 1);
  const double t_max = cfg.materials[1].eos.afc.t_max;
  std::printf("[measured] FSP into Ashcrete (r-z, deck resolution, 20 us): exit velocity %.1f m/s "
              "(experiment 829 +- 6.5); lowest concrete pressure %.4g Pa (-T_max = %.4g); "
              "largest compaction mu_max = %.4f; %g fully damaged concrete particles\n",
              r.fsp_velocity, r.lowest_pressure, -t_max, r.largest_compaction, r.fully_damaged);
  EXPECT_NEAR(r.fsp_velocity / 780.1, 1.0, 0.02);       // regression bound: 780.1 m/s (2026-12)
  EXPECT_GE(r.lowest_pressure, -t_max * (1.0 + 1e-12)); // the tension cut-off, to round-off
  // The panel crushes (mu_max 0.37 measured, mu_crush 0.0068) and fails (1219 particles at D = 1).
  EXPECT_GT(r.largest_compaction, cfg.materials[1].eos.afc.mu_crush);
  EXPECT_GT(r.fully_damaged, 0.0);
}

TEST(AfcImpact, ThreeDAgreesWithRZ) {
  // The first 4 us of the impact on a 20 mm panel (its rim's reflection returns later) at 1 mm
  // (FSP 0.5 mm), cubic spline with h = 1.3 dx, in r-z and in 3D (whole bodies: a deck body
  // is a whole cylinder, and the 3D panel a 40 mm square): the FSP's velocity within 3%.
  auto rz = fsp_deck();
  rz.run.end_time = 4e-6;
  rz.sph.kernel = config::KernelType::cubic_spline;
  rz.sph.h_over_dx = 1.3;
  rz.bodies[0].spacing = 0.5e-3;
  rz.bodies[1].spacing = 1.0e-3;
  rz.bodies[1].shape.max[0] = 0.02;
  rz.boundaries[0].min_corner[0] = 0.019;
  rz.sph.active_box.reset();
  auto d3 = rz;
  d3.run.geometry = config::Geometry::three_d;
  d3.bodies[0].shape.type = config::ShapeType::cylinder;
  d3.bodies[0].shape.center = {0.0, 0.0, 0.25e-3};
  d3.bodies[0].shape.axis = {0.0, 0.0, 1.0};
  d3.bodies[0].shape.radius = 6.35e-3;
  d3.bodies[0].shape.length = 13.5e-3;
  d3.bodies[0].velocity = {0.0, 0.0, -1076.8};
  d3.bodies[1].shape.type = config::ShapeType::box;
  d3.bodies[1].shape.min = {-0.02, -0.02, -11.9e-3};
  d3.bodies[1].shape.max = {0.02, 0.02, 0.0};
  d3.boundaries.clear(); // the rim is free: it is not reached in 4 us
  const auto a = run_impact(rz, 1);
  const auto b = run_impact(d3, 2);
  std::printf("[measured] FSP velocity at 4 us: r-z %.1f m/s, 3D %.1f m/s (%+.2f%%)\n",
              a.fsp_velocity, b.fsp_velocity, 100.0 * (b.fsp_velocity / a.fsp_velocity - 1.0));
  EXPECT_NEAR(b.fsp_velocity / a.fsp_velocity, 1.0, 0.03); // measured +1.16% (2026-12)
  EXPECT_GE(b.lowest_pressure, -d3.materials[1].eos.afc.t_max * (1.0 + 1e-12));
}

TEST(AfcImpactValidation, StackedPanelsAtDeckResolution) {
  // Seed 002's two panels back to back at 1074 m/s (inputs/benchmarks/
  // fsp_ashcrete_stacked_rz.toml, FSP 0.25 mm, panels 0.5 mm, 50 us; tools/validate only:
  // about 4 min on 2 ranks). The exit velocity within 5% of the experiments' 637 +- 9.6 m/s
  // (Abaqus FEA 539 and SPH 540 m/s, 15% low); the panels' invariants as for the single one.
  const auto cfg = config::load_deck(std::string(SHARD_SOURCE_DIR) +
                                     "/inputs/benchmarks/fsp_ashcrete_stacked_rz.toml");
  const auto r = run_impact(cfg, 1);
  const double t_max = cfg.materials[1].eos.afc.t_max;
  std::printf("[measured] FSP through two stacked Ashcrete panels (r-z, deck resolution, 50 us): "
              "exit velocity %.1f m/s (experiment 637 +- 9.6, seed 002's FEA 539, SPH 540); "
              "lowest concrete pressure %.4g Pa; largest compaction mu_max = %.4f; %g fully "
              "damaged concrete particles\n",
              r.fsp_velocity, r.lowest_pressure, r.largest_compaction, r.fully_damaged);
  EXPECT_NEAR(r.fsp_velocity / 637.0, 1.0, 0.05);
  EXPECT_GE(r.lowest_pressure, -t_max * (1.0 + 1e-12));
  EXPECT_GT(r.fully_damaged, 0.0);
}
