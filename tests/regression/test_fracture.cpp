// Fracture verification: the Grady-Kipp rate dependence of the fracture stress in a bar pulled
// at constant strain rate (slope 3/(m+3)), no tension in fully damaged particles, and a spall
// plane where the release waves of a symmetric plate impact first cross.
#include <gtest/gtest.h>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "shard/material/damage/damage_model.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

// The largest principal stress (tension positive) of real particle i.
double tension(const core::ParticleStore& s, std::size_t i) {
  return material::largest_principal_value(material::cauchy_stress(s, i));
}

// The peak over time of the mean sigma_xx (tension positive) of the bar's middle third, at the
// strain rate `rate`; the largest tension carried by a fully damaged particle goes to
// `damaged_tension`.
double fracture_stress(double rate, double& damaged_tension) {
  auto cfg = verification::verification_deck("grady_kipp_bar");
  cfg.bodies[0].expansion->rate = rate;
  cfg.boundaries[0].velocity[0] = -rate * 3e-3;
  cfg.boundaries[1].velocity[0] = rate * 3e-3;
  // The stress rises at M eps_dot (M = rho c_L^2 = 2.7e11 Pa); at 5e3 1/s it peaks near
  // 65 ns, and the time to fracture falls as eps_dot^(-m/(m+3)).
  cfg.run.end_time = 2.5e-7 * std::pow(5e3 / rate, 1.0 / 3.0);
  double peak = 0.0;
  verification::run_observed(cfg, [&](const core::ParticleStore& s, double) {
    double sum = 0.0, n = 0.0;
    for (std::size_t i = 0; i < s.n_real(); ++i) {
      if (s.x[i] > 2e-3 && s.x[i] < 4e-3) {
        sum += s.stress_deviator[i * 6] - s.p[i];
        n += 1.0;
      }
      if (s.damage[i] >= 1.0)
        damaged_tension = std::max(damaged_tension, tension(s, i));
    }
    peak = std::max(peak, n > 0.0 ? sum / n : 0.0);
  });
  return peak;
}

} // namespace

TEST(GradyKippBar, FractureStressGrowsWithStrainRateAsTheTheoryPredicts) {
  // Least-squares slope of log sigma_f over log eps_dot for two decades of rate; Grady-Kipp:
  // 3 / (m + 3) = 2/3 for m = 1.5. Criterion: within 10%.
  const std::vector<double> rates{5e3, 5e4, 5e5};
  std::vector<double> lx, ly;
  double damaged_tension = -std::numeric_limits<double>::infinity();
  for (const double rate : rates) {
    const double sigma_f = fracture_stress(rate, damaged_tension);
    std::printf("[measured] Grady-Kipp bar: eps_dot = %.0e 1/s, fracture stress %.4e Pa\n", rate,
                sigma_f);
    lx.push_back(std::log(rate));
    ly.push_back(std::log(sigma_f));
  }
  const double mx = (lx[0] + lx[1] + lx[2]) / 3.0, my = (ly[0] + ly[1] + ly[2]) / 3.0;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    sxy += (lx[k] - mx) * (ly[k] - my);
    sxx += (lx[k] - mx) * (lx[k] - mx);
  }
  const double slope = sxy / sxx, expected = 3.0 / (1.5 + 3.0);
  std::printf("[measured] Grady-Kipp bar: slope %.4f, theory %.4f (%+.1f%%)\n", slope, expected,
              100.0 * (slope / expected - 1.0));
  EXPECT_NEAR(slope / expected, 1.0, 0.10); // measured +1.7% (2026-12)
  // A fully damaged particle carries no tension.
  std::printf("[measured] largest tension in a fully damaged particle: %.3e Pa\n", damaged_tension);
  EXPECT_LE(damaged_tension, 0.0);
}

TEST(Spall1D, SpallPlaneFormsWhereTheReleaseWavesCross) {
  // Flyer 2 mm, target 6 mm, elastic steel: the releases cross at x = 6 - 2 = 4 mm at
  // t = (a + b) / c_L. The first particle to start damaging and the first to be fully damaged
  // (where the target separates) must lie within 2 h of that plane. The onset time is reported:
  // the SPH free surfaces and the impact start delay the waves by O(h / c_L) each.
  const auto cfg = verification::verification_deck("spall_1d");
  const double h = cfg.sph.h_over_dx * cfg.bodies[1].spacing;
  double onset_x = 0.0, onset_t = -1.0, full_x = 0.0, full_t = -1.0;
  double damaged_tension = -std::numeric_limits<double>::infinity();
  verification::run_observed(cfg, [&](const core::ParticleStore& s, double t) {
    for (std::size_t i = 0; i < s.n_real(); ++i) {
      if (onset_t < 0.0 && s.damage[i] > 0.0) {
        onset_t = t;
        onset_x = s.x[i];
      }
      if (full_t < 0.0 && s.damage[i] >= 1.0) {
        full_t = t;
        full_x = s.x[i];
      }
      if (s.damage[i] >= 1.0)
        damaged_tension = std::max(damaged_tension, tension(s, i));
    }
  });
  const double c_L = std::sqrt((7850.0 * 4570.0 * 4570.0 + 4.0 * 80e9 / 3.0) / 7850.0);
  std::printf("[measured] spall: onset at x = %.4f mm, t = %.4f us; first full damage at "
              "x = %.4f mm, t = %.4f us (releases cross at 4 mm, %.4f us; h = %.3f mm)\n",
              onset_x * 1e3, onset_t * 1e6, full_x * 1e3, full_t * 1e6, 8e-3 / c_L * 1e6, h * 1e3);
  ASSERT_GT(full_t, 0.0) << "the target did not spall";
  EXPECT_NEAR(onset_x, 4e-3, 2.0 * h); // measured -1.2 h (2026-12)
  EXPECT_NEAR(full_x, 4e-3, 2.0 * h);  // measured -1.7 h
  EXPECT_GT(onset_t, 8e-3 / c_L);      // no damage before the releases meet
  EXPECT_LE(damaged_tension, 0.0);
}

TEST(Spall1D, SmoothingLengthSeparationShrinksTheDamagedParticles) {
  // The spall problem with the other separation method of seed 000: a fully damaged particle's
  // h is 0.8 of the h its density gives, and the target still spalls at the crossing plane.
  auto cfg = verification::verification_deck("spall_1d");
  cfg.materials[0].damage.separation = config::Separation::smoothing_length;
  // h is set from the density (and the damage) when a step's rates are evaluated: compare the
  // particles that were fully damaged already at the step before, with a tolerance for the
  // density change over one step.
  double worst = 0.0, full_x = 0.0;
  bool full = false;
  std::vector<std::int64_t> before, now;
  verification::run_observed(cfg, [&](const core::ParticleStore& s, double) {
    now.clear();
    for (std::size_t i = 0; i < s.n_real(); ++i)
      if (s.damage[i] >= 1.0) {
        if (!full)
          full_x = s.x[i];
        full = true;
        now.push_back(s.id[i]);
        if (std::find(before.begin(), before.end(), s.id[i]) == before.end())
          continue;
        const double h_density = cfg.sph.h_over_dx * s.m[i] / s.rho[i];
        worst = std::max(worst, std::abs(s.h[i] / h_density - 0.8));
      }
    before = now;
  });
  ASSERT_TRUE(full);
  std::printf("[measured] smoothing-length separation: h / h(rho) of fully damaged particles "
              "within %.1e of 0.8; first full damage at %.4f mm\n",
              worst, full_x * 1e3);
  EXPECT_LT(worst, 5e-4); // measured 5.0e-5 (2026-12); 10x
  EXPECT_NEAR(full_x, 4e-3, 2.0 * cfg.sph.h_over_dx * cfg.bodies[1].spacing); // measured +1.4 h
}

namespace {

// The values of `field` (one per particle) of the column of particles k (0: on the axis) of the
// r-z lattice with spacing dx, ordered by z, in the target (z > 0).
std::vector<double> column(const core::ParticleStore& s, const std::vector<double>& field, int k,
                           double dx) {
  std::vector<std::pair<double, double>> zf;
  for (std::size_t i = 0; i < s.n_real(); ++i)
    if (std::abs(s.x[2 * i] - (k + 0.5) * dx) < 0.3 * dx && s.x[2 * i + 1] > 0.0)
      zf.emplace_back(s.x[2 * i + 1], field[i]);
  std::sort(zf.begin(), zf.end());
  std::vector<double> out;
  for (const auto& [z, f] : zf)
    out.push_back(f);
  return out;
}

// max_z |f_axis - f_rows| / max_z |f_rows|, f_rows the mean of the columns 1 to 3.
double axis_error(const core::ParticleStore& s, const std::vector<double>& field, double dx) {
  const auto axis = column(s, field, 0, dx);
  std::vector<double> rows(axis.size(), 0.0);
  for (int k = 1; k <= 3; ++k) {
    const auto c = column(s, field, k, dx);
    EXPECT_EQ(c.size(), axis.size());
    for (std::size_t n = 0; n < std::min(c.size(), rows.size()); ++n)
      rows[n] += c[n] / 3.0;
  }
  double diff = 0.0, scale = 0.0;
  for (std::size_t n = 0; n < axis.size(); ++n) {
    diff = std::max(diff, std::abs(axis[n] - rows[n]));
    scale = std::max(scale, std::abs(rows[n]));
  }
  return diff / scale;
}

} // namespace

TEST(SpallRZ, AxisCarriesTheSameSolutionAsTheRowsOffIt) {
  // The axis-quality check of the spall problem in r-z (uniaxial strain by a wall at r = 2 mm):
  // pressure and axial velocity on the axis against the mean of the rows 1 to 3 off it while the
  // waves cross (0.6, 1.0, 1.4 us), and at the end the damaged thickness (the integral of D
  // along z) and its centre, within 5%; the spall plane at z = 4 mm within 2 h.
  const auto cfg = verification::verification_deck("spall_rz");
  const double dx = cfg.bodies[1].spacing, h = cfg.sph.h_over_dx * dx;
  std::vector<double> checks{0.6e-6, 1.0e-6, 1.4e-6};
  double worst_p = 0.0, worst_v = 0.0;
  std::vector<double> thickness(4, 0.0), centre(4, 0.0);
  verification::run_observed(cfg, [&](const core::ParticleStore& s, double t) {
    if (!checks.empty() && t >= checks.front()) {
      checks.erase(checks.begin());
      std::vector<double> vz(s.n_real());
      for (std::size_t i = 0; i < s.n_real(); ++i)
        vz[i] = s.v[2 * i + 1];
      worst_p = std::max(worst_p, axis_error(s, s.p, dx));
      worst_v = std::max(worst_v, axis_error(s, vz, dx));
    }
    if (t >= cfg.run.end_time * (1.0 - 1e-12)) {
      std::vector<double> z(s.n_real());
      for (std::size_t i = 0; i < s.n_real(); ++i)
        z[i] = s.x[2 * i + 1];
      for (int k = 0; k < 4; ++k) {
        const auto d = column(s, s.damage, k, dx);
        const auto zk = column(s, z, k, dx);
        double sum = 0.0, moment = 0.0;
        for (std::size_t n = 0; n < d.size(); ++n) {
          sum += d[n];
          moment += d[n] * zk[n];
        }
        thickness[static_cast<std::size_t>(k)] = sum * dx;
        centre[static_cast<std::size_t>(k)] = sum > 0.0 ? moment / sum : 0.0;
      }
    }
  });
  const double rows_thickness = (thickness[1] + thickness[2] + thickness[3]) / 3.0;
  const double rows_centre = (centre[1] + centre[2] + centre[3]) / 3.0;
  std::printf("[measured] spall r-z: axis vs rows 1-3: pressure %.2f%%, axial velocity %.2f%% "
              "(max over the profiles); damaged thickness %.4f vs %.4f mm (%+.2f%%), centre "
              "%.4f vs %.4f mm\n",
              100.0 * worst_p, 100.0 * worst_v, thickness[0] * 1e3, rows_thickness * 1e3,
              100.0 * (thickness[0] / rows_thickness - 1.0), centre[0] * 1e3, rows_centre * 1e3);
  // The axis criterion, 5%, and the spall plane's; measured (2026-12) 2.51%, 1.08% and +0.57%,
  // the centres -0.27 h and -0.20 h.
  EXPECT_TRUE(checks.empty());
  EXPECT_LT(worst_p, 0.05);
  EXPECT_LT(worst_v, 0.05);
  ASSERT_GT(rows_thickness, 0.0) << "the target did not spall";
  EXPECT_NEAR(thickness[0] / rows_thickness, 1.0, 0.05);
  EXPECT_NEAR(centre[0], 4e-3, 2.0 * h);
  EXPECT_NEAR(rows_centre, 4e-3, 2.0 * h);
}
