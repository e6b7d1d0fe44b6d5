// Gas problems in the axisymmetric geometry (r-z, summation density): the Sedov blast and the
// Noh implosion with their centre on the axis, the energy balance of the pairs with axis ghosts,
// and implosions onto the axis with a weak viscosity and none. The Noh plateau and its axis
// criterion (the particles next to the axis within 5% of the off-axis solution), and the shock
// radius and energy conservation of the blast are checked in CI; the blast's axis criterion runs
// at four times the deck's resolution in tools/validate.
#include <gtest/gtest.h>

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "shard/analysis/sedov_taylor.hpp"
#include "shard/app/simulation.hpp"
#include "shard/config/deck.hpp"
#include "shard/integrate/state_check.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

// Mean density of the particles with r (distance from the origin) in [lo, hi) whose distance
// from the axis lies in [a, b).
double strip_density(const verification::Run& run, double lo, double hi, double a, double b) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < run.r.size(); ++i) {
    const double radial = run.x[i * 2];
    if (run.r[i] >= lo && run.r[i] < hi && radial >= a && radial < b) {
      sum += run.rho[i];
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

// The same split into the particles within `axis_width` of the axis and those beyond
// `off_axis`.
struct AxisSplit {
  double axis = 0.0, off = 0.0;
};
AxisSplit axis_split(const verification::Run& run, double lo, double hi, double axis_width,
                     double off_axis) {
  return {strip_density(run, lo, hi, 0.0, axis_width),
          strip_density(run, lo, hi, off_axis, std::numeric_limits<double>::infinity())};
}

// The scatter of the axis measure itself: the density of 2 dx strips [c, c + 2) dx away from the
// axis (c = 4, 6, ... while the strip ends within R / 2) relative to `off`, their mean and
// standard deviation.
struct StripScatter {
  double mean = 0.0, deviation = 0.0;
};
StripScatter strip_scatter(const verification::Run& run, double lo, double hi, double dx,
                           double radius, double off) {
  std::vector<double> ratio;
  for (int c = 4; (c + 2) * dx <= 0.5 * radius; c += 2)
    ratio.push_back(strip_density(run, lo, hi, c * dx, (c + 2) * dx) / off - 1.0);
  StripScatter out;
  for (const double q : ratio)
    out.mean += q / static_cast<double>(ratio.size());
  for (const double q : ratio)
    out.deviation += (q - out.mean) * (q - out.mean) / static_cast<double>(ratio.size());
  out.deviation = std::sqrt(out.deviation);
  return out;
}

struct SedovRZ {
  double shock = 0.0, exact = 0.0, energy_error = 0.0;
  AxisSplit shell;
  StripScatter strips;
};

// The blast of sedov_rz.toml, at the deck's spacing or at `spacing` (m).
SedovRZ sedov_rz(double spacing = 0.0) {
  auto cfg = verification::verification_deck("sedov_rz");
  if (spacing > 0.0)
    cfg.bodies.front().spacing = spacing;
  const auto run = verification::run(cfg);
  const analysis::SedovTaylor sedov(5.0 / 3.0, 3);
  const double dx = cfg.bodies.front().spacing;
  SedovRZ out;
  out.exact = sedov.shock_radius(1.0, 1.0, run.summary.time); // the deposit is half of 1 J
  out.shock = verification::shock_radius_half_height(run, dx, 1.0);
  out.energy_error = run.summary.energy_error;
  const double lo = 0.85 * out.exact, hi = 1.05 * out.exact;
  out.shell = axis_split(run, lo, hi, 2.0 * dx, 3.0 * dx);
  out.strips = strip_scatter(run, lo, hi, dx, out.exact, out.shell.off);
  std::printf("[measured] Sedov r-z: shock radius %.4f, exact %.4f, error %+.2f%%; energy error "
              "%.2e; shell density next to the axis %.4f, off it %.4f (%+.2f%%); 2 dx strips "
              "away from the axis: %+.2f%% +- %.2f%%\n",
              out.shock, out.exact, 100.0 * (out.shock / out.exact - 1.0), out.energy_error,
              out.shell.axis, out.shell.off, 100.0 * (out.shell.axis / out.shell.off - 1.0),
              100.0 * out.strips.mean, 100.0 * out.strips.deviation);
  return out;
}

} // namespace

TEST(CylindricalGas, SedovShockRadiusAndEnergy) {
  const auto r = sedov_rz();
  // The criteria of the 2D and 3D blasts: measured +1.65% and 2.9e-4 (2026-12).
  EXPECT_NEAR(r.shock / r.exact, 1.0, 0.03);
  EXPECT_LT(std::abs(r.energy_error), 1e-3);
  // The axis criterion (5%) needs a finer lattice (CylindricalGasValidation.SedovAxis). Here the
  // shell next to the axis is measured at -5.6% (2026-12), and the same measure on strips away
  // from the axis, which carry no axis artefact, at -2.5% +- 2.0%: these within the criterion's
  // 5%, and the axis strip within 10%, catch an axis artefact growing.
  EXPECT_NEAR(r.shell.axis / r.shell.off, 1.0, 0.10);
  EXPECT_LT(std::abs(r.strips.mean), 0.05);
  EXPECT_LT(r.strips.deviation, 0.05);
}

// The axis criterion at dx = 0.0025 (57,600 particles), where the same measure on 2 dx strips away
// from the axis scatters by 0.8%; at the deck's dx = 0.01 (3,600 particles) that scatter is 2-3%,
// as large as half the tolerance, and the strip holds two columns of about 20 particles.
TEST(CylindricalGasValidation, SedovAxis) {
  const auto r = sedov_rz(0.0025);
  EXPECT_NEAR(r.shock / r.exact, 1.0, 0.03);
  EXPECT_NEAR(r.shell.axis / r.shell.off, 1.0, 0.05);
  // The measure resolves the criterion: on the strips away from the axis its bias and scatter
  // stay within half the tolerance (measured -1.1% +- 0.8%, 2026-12).
  EXPECT_LT(std::abs(r.strips.mean), 0.025);
  EXPECT_LT(r.strips.deviation, 0.025);
  EXPECT_LT(std::abs(r.energy_error), 1e-3); // measured 1.0e-4 (2026-12); 10x
}

// The semi-discrete energy balance sum_i m_i (v_i . a_i + du_i/dt) of a hot gas sphere on the
// axis with a smooth but irregular velocity and internal energy: zero to round-off with the axis
// energy correction (the real pairs and the hoop terms cancel by construction, the correction
// takes up what the pairs with axis ghosts create), and of the order of the truncation error
// without it.
TEST(CylindricalGas, AxisEnergyCorrectionClosesTheEnergyBalance) {
  const auto balance = [](bool corrected) {
    auto cfg = config::parse_deck(R"(
[run]
title = "r-z energy balance"
geometry = "2d-cylindrical"
end_time = 1.0
[sph]
density = "summation"
[[material]]
name = "gas"
density = 1.0
eos = { type = "ideal-gas", gamma = 1.4 }
[[body]]
material = "gas"
shape = { type = "disk", center = [0.0, 0.0], radius = 0.1 }
spacing = 0.01
internal_energy = 1.0
)",
                                  "rz_energy_balance.toml");
    cfg.sph.axis_energy_correction = corrected;
    const auto sim = verification::rates_of_initial_state(cfg, [](core::ParticleStore& s) {
      for (std::size_t i = 0; i < s.n_real(); ++i) {
        const double r = s.x[2 * i], z = s.x[2 * i + 1];
        s.v[2 * i] = r * (3.0 + 20.0 * z) + 40.0 * r * r;
        s.v[2 * i + 1] = -2.0 * z + 30.0 * r * r + 10.0 * z * z;
        s.u[i] = 1.0 + 30.0 * r * r - 5.0 * z;
      }
    });
    const auto& s = sim->store();
    double rate = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < s.n_real(); ++i) {
      const double kinetic = s.m[i] * (s.v[2 * i] * s.a[2 * i] + s.v[2 * i + 1] * s.a[2 * i + 1]);
      rate += kinetic + s.m[i] * s.du_dt[i];
      scale += std::abs(kinetic);
    }
    return rate / scale;
  };
  const double with = balance(true), without = balance(false);
  std::printf("[measured] r-z energy balance sum m (v.a + du/dt) / sum m |v.a|: %.1e with the "
              "axis energy correction, %.1e without\n",
              with, without);
  EXPECT_LT(std::abs(with), 1e-12);   // round-off: measured 3e-17 (2026-12)
  EXPECT_GT(std::abs(without), 1e-4); // the truncation error: measured 7.8e-4 (2026-12)
}

// A cylindrical implosion onto the axis, v = (-1, 0), with a weak viscosity. With the pair terms
// of the areal-mass density (theory manual, section 12) it runs to the end with alpha = 0.5,
// beta = 1, where the particles next to the axis used to fall onto it within 25 steps. Without
// any viscosity it still fails: the time step collapses (from 1.5e-3 s to 1e-9 s by step 39), and
// the run must stop on that, with or without the axis energy correction, rather than crawl on.
namespace {

struct ImplosionRun {
  std::string failure; // the physics failure's message, empty if the run reached its end
  double energy_error = 0.0;
};

ImplosionRun implosion(bool corrected, double alpha, double beta) {
  auto cfg = config::parse_deck(R"(
[run]
title = "cylindrical implosion onto the axis, weak viscosity"
geometry = "2d-cylindrical"
end_time = 0.3
[sph]
density = "summation"
[[material]]
name = "gas"
density = 1.0
eos = { type = "ideal-gas", gamma = 1.6666666666666667 }
[[body]]
material = "gas"
shape = { type = "rectangle", min = [0.0, 0.0], max = [0.3, 0.1] }
spacing = 0.01
velocity = [-1.0, 0.0]
internal_energy = 1e-6
[[boundary]]
type = "periodic"
axis = "y"
min = 0.0
max = 0.1
)",
                                "rz_axis_implosion.toml");
  cfg.sph.viscosity.alpha = alpha;
  cfg.sph.viscosity.beta = beta;
  cfg.sph.axis_energy_correction = corrected;
  app::RunOptions opt;
  opt.write_output = false;
  opt.progress = false;
  opt.report = false;
  app::Simulation sim(cfg, MPI_COMM_WORLD, opt);
  ImplosionRun out;
  try {
    out.energy_error = sim.run().energy_error;
  } catch (const integrate::PhysicsFailure& e) {
    out.failure = e.what();
  }
  // A failed run has no energy error to report.
  if (out.failure.empty())
    std::printf("[measured] r-z implosion, alpha = %.1f, beta = %.1f, %s the axis energy "
                "correction: reached its end (energy error %.1e)\n",
                alpha, beta, corrected ? "with" : "without", out.energy_error);
  else
    std::printf("[measured] r-z implosion, alpha = %.1f, beta = %.1f, %s the axis energy "
                "correction: %s\n",
                alpha, beta, corrected ? "with" : "without", out.failure.c_str());
  return out;
}

} // namespace

TEST(CylindricalGas, AWeakViscosityImplosionOntoTheAxisRunsToTheEnd) {
  const auto run = implosion(true, 0.5, 1.0);
  EXPECT_EQ(run.failure, "");
  EXPECT_LT(std::abs(run.energy_error), 1e-3); // measured 2.2e-4 (2026-12)
}

TEST(CylindricalGas, ACollapsingTimeStepStopsTheRun) {
  for (const bool corrected : {true, false})
    EXPECT_NE(implosion(corrected, 0.0, 0.0).failure.find("the time step has collapsed"),
              std::string::npos);
}

TEST(CylindricalGas, NohPlateauAndAxis) {
  const auto cfg = verification::verification_deck("noh_rz");
  const auto run = verification::run(cfg);
  const double dx = cfg.bodies.front().spacing;
  const auto plateau = axis_split(run, 0.09, 0.17, 2.0 * dx, 2.0 * dx);
  std::printf("[measured] Noh r-z: density in [0.09, 0.17) off the axis %.3f (%+.2f%% of 64), "
              "within 2 dx of the axis %.3f (%+.2f%% of off-axis); energy error %.2e\n",
              plateau.off, 100.0 * (plateau.off / 64.0 - 1.0), plateau.axis,
              100.0 * (plateau.axis / plateau.off - 1.0), run.summary.energy_error);
  // The plateau criterion of the Noh problems and the axis criterion: measured -4.58% and +3.20%
  // (2026-12).
  EXPECT_NEAR(plateau.off / 64.0, 1.0, 0.05);
  EXPECT_NEAR(plateau.axis / plateau.off, 1.0, 0.05);
  EXPECT_LT(std::abs(run.summary.energy_error), 3e-4); // measured 2.9e-5 (2026-12); 10x
}
