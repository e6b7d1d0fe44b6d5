// Benchmark 2 of the design card, steel-plate spall after Mock & Holt (seed 000) in r-z, at CI
// resolution: the free-surface velocity on the axis (its first plateau is the impact speed of a
// symmetric impact, and its pull-back measures the spall strength) and the depth of the spall
// plane against the wave-timing crossing of the releases. The production resolution of the
// decks runs in tools/validate (SpallBenchmarkValidation).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "shard/analysis/free_surface_probe.hpp"
#include "shard/config/deck.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

struct SpallResult {
  // The deck's probe "rear" (the axis particle of the target's rear face, z velocity) and its
  // pull-back analysis (analysis::analyse_pullback): the first maximum of the free-surface
  // velocity, the minimum that follows it, and 0.5 rho0 c0 du.
  double peak_velocity = 0.0;     // m/s
  double pullback_velocity = 0.0; // m/s
  double strength = 0.0;          // Pa
  // m, z of the first fully damaged target particle near the axis; -1 while there is none
  double spall_depth = -1.0;
  double damaged_fraction = 0.0; // of the target's particles near the axis, fully damaged
  // At the end: of the target's and of the flyer's mass, fully damaged; the band of the target
  // particles near the axis with D >= 0.5, its extent in z (from the lowest to the highest
  // such particle, plus one spacing) and its mean z.
  double target_mass_damaged = 0.0, flyer_mass_damaged = 0.0;
  double band_thickness = 0.0, band_centre = -1.0;
};

config::Config benchmark_deck(const std::string& name) {
  return config::load_deck(std::string(SHARD_SOURCE_DIR) + "/inputs/benchmarks/" + name + ".toml");
}

// Runs the deck with the bodies' lattice at `spacing`; "near the axis" is r < 5 mm, where the
// plates' edges (20 mm away) are not felt before the end.
SpallResult run_spall(config::Config cfg, double spacing) {
  for (auto& b : cfg.bodies)
    b.spacing = spacing;
  SpallResult out;
  // The probe as a run samples it: its particles chosen from the initial lattice (all of it on
  // one rank), a sample after the setup and after every step.
  const config::Probe& probe = cfg.probes.at(0);
  analysis::ProbeSet rear;
  std::int64_t step = 0;
  std::vector<analysis::ProbeSample> record;
  verification::run_observed(cfg, [&](const core::ParticleStore& s, double t) {
    if (t == 0.0)
      rear = analysis::select_probe_particles(cfg, probe, s);
    record.push_back(analysis::measure_probe(rear, probe.direction, s, step++, t, MPI_COMM_WORLD));
    double n = 0.0, full = 0.0;
    for (std::size_t i = 0; i < s.n_real(); ++i) {
      if (s.x[2 * i] > 5e-3 || s.body[i] != 1.0)
        continue;
      n += 1.0;
      if (s.damage[i] >= 1.0) {
        full += 1.0;
        if (out.spall_depth < 0.0 && s.x[2 * i + 1] > 1e-3)
          out.spall_depth = s.x[2 * i + 1];
      }
    }
    out.damaged_fraction = full / n;
    if (t < cfg.run.end_time * (1.0 - 1e-12))
      return;
    double mass[2] = {0.0, 0.0}, broken[2] = {0.0, 0.0};
    double lo = 1e300, hi = -1e300, z_sum = 0.0, count = 0.0;
    for (std::size_t i = 0; i < s.n_real(); ++i) {
      const auto b = static_cast<std::size_t>(s.body[i]);
      mass[b] += s.m[i];
      broken[b] += s.damage[i] >= 1.0 ? s.m[i] : 0.0;
      if (b == 1 && s.x[2 * i] < 5e-3 && s.damage[i] >= 0.5) {
        lo = std::min(lo, s.x[2 * i + 1]);
        hi = std::max(hi, s.x[2 * i + 1]);
        z_sum += s.x[2 * i + 1];
        count += 1.0;
      }
    }
    out.flyer_mass_damaged = broken[0] / mass[0];
    out.target_mass_damaged = broken[1] / mass[1];
    if (count > 0.0) {
      out.band_thickness = hi - lo + spacing;
      out.band_centre = z_sum / count;
    }
  });
  const auto& material = cfg.materials[static_cast<std::size_t>(rear.material)];
  const auto report = analysis::report_probe(probe, material, record, record.front().sound_speed);
  EXPECT_TRUE(report.pullback.has_pullback) << cfg.run.title;
  EXPECT_TRUE(report.eos_sound_speed); // c0 = 4578 m/s of the linear Us-Up
  out.peak_velocity = report.pullback.peak_velocity;
  out.pullback_velocity = report.pullback.pullback_velocity;
  out.strength = report.spall_strength;
  return out;
}

// The acoustic estimate of the spall strength from the pull-back, 0.5 rho0 c0 du (Novikov,
// Chernov & Astakhov 1966; Romanchenko & Stepanov 1980), of the probe's material.
double spall_strength(const SpallResult& r) {
  return r.strength;
}

void report(const char* what, const SpallResult& r) {
  const double strength = spall_strength(r);
  char depth[32] = "none";
  if (r.spall_depth >= 0.0)
    std::snprintf(depth, sizeof depth, "z = %.3f mm", r.spall_depth * 1e3);
  std::printf("[measured] %s: free surface on the axis peaks at %.4f m/s, pulls back to %.4f m/s "
              "(spall strength 0.5 rho0 c0 du = %.4f GPa); first full damage: %s; fully "
              "damaged: %.1f%% of the target near the axis\n",
              what, r.peak_velocity, r.pullback_velocity, strength / 1e9, depth,
              100.0 * r.damaged_fraction);
  std::printf("[measured] %s: fully damaged mass: target %.2f%%, flyer %.2f%%; D >= 0.5 near the "
              "axis: band %.3f mm thick, centred at z = %.3f mm\n",
              what, 100.0 * r.target_mass_damaged, 100.0 * r.flyer_mass_damaged,
              r.band_thickness * 1e3, r.band_centre * 1e3);
}

// The physics checks of both resolutions, h the smoothing length.
//  - The first plateau of the free surface: u_fs = 2 u_p = the impact speed in a symmetric
//    impact of a fluid; strength makes it differ by up to the elastic-plastic hysteresis,
//    about 2 Y0 / (rho0 c_L) = 34 m/s for Y0 = A = 792 MPa.
//  - 150 m/s (below the spall threshold, 3 GPa +-10%, in tension): no spall: the free surface
//    velocity swings back by most of its peak and under 5% of the target is fully damaged.
//  - 250 m/s: a spall plane where the releases first cross, z = 6 - 3 = 3 mm, within 2 h; the
//    pull-back arrested at a spall strength within the threshold band widened by the 10%
//    uncertainty of the acoustic estimate, 2.43 to 3.63 GPa.
//  - At 150 m/s too, the tension that the swing of the free surface measures stays below the
//    band's top, and what little fails, fails at the crossing.
// Measured (2026-12; at 0.25 mm, and at the decks' 0.1 mm): peaks 142.0 and 233.4 m/s (143.3,
// 233.4); at 150 m/s pull-back to 14.9 m/s, none fully damaged near the axis (18.5 m/s, none);
// at 250 m/s full damage first at 3.334 mm, 2.79 GPa (3.134 mm, 2.76 GPa).
void check(const config::Config& cfg, double speed, const SpallResult& r, double h) {
  report(cfg.run.title.c_str(), r);
  EXPECT_NEAR(r.peak_velocity, speed, 2.0 * 792e6 / (7830.0 * 5900.0)) << speed << " m/s";
  // The flyer is not spalled (its releases never meet at a tension above the threshold): at
  // most 1% of its mass fully damaged; measured 0 at 0.25 and 0.1 mm (2026-12).
  EXPECT_LE(r.flyer_mass_damaged, 0.01) << speed << " m/s";
  if (speed < 200.0) {
    EXPECT_LT(r.pullback_velocity, 0.3 * r.peak_velocity) << speed << " m/s";
    EXPECT_LT(r.damaged_fraction, 0.05) << speed << " m/s";
    // Below incipient spall: at most 2% of the target fully damaged; measured 0.24% (0.25 mm)
    // and 1.29% (0.1 mm) (2026-12).
    EXPECT_LE(r.target_mass_damaged, 0.02) << speed << " m/s";
  } else {
    // A spall band, not a spalled half: measured 17.8% of the target fully damaged and a
    // D >= 0.5 band 2.3 mm thick at 0.25 mm, 15.6% and 2.7 mm at 0.1 mm (2026-12; 43% and
    // 4.2 mm before the growth was gated by the threshold). The band's width is set by the
    // growth time of the Cagnoux-Glenn law (theory manual, section 13.3), not by the
    // resolution; these bounds catch a return to the latched growth.
    EXPECT_LT(r.target_mass_damaged, 0.25) << speed << " m/s";
    EXPECT_LT(r.band_thickness, 3.5e-3) << speed << " m/s";
    ASSERT_GT(r.spall_depth, 0.0) << "no spall at " << speed << " m/s";
    EXPECT_GT(spall_strength(r), 2.43e9) << speed << " m/s";
  }
  EXPECT_LT(spall_strength(r), 3.63e9) << speed << " m/s";
  if (r.spall_depth >= 0.0) {
    EXPECT_NEAR(r.spall_depth, 3e-3, 2.0 * h) << speed << " m/s";
  }
}

} // namespace

TEST(SpallBenchmark, SteelPlatesAtCiResolution) {
  // 0.25 mm spacing (h = 0.5 mm; 80 x 36 particles).
  const double spacing = 0.25e-3;
  for (const double speed : {150.0, 250.0}) {
    const auto cfg = benchmark_deck("spall_steel_plates_rz_" + std::to_string(int(speed)));
    check(cfg, speed, run_spall(cfg, spacing), 2.0 * spacing);
  }
}

TEST(SpallBenchmarkValidation, SteelPlatesAtTheDecksResolution) {
  for (const double speed : {150.0, 250.0}) {
    const auto cfg = benchmark_deck("spall_steel_plates_rz_" + std::to_string(int(speed)));
    const double spacing = cfg.bodies[0].spacing;
    check(cfg, speed, run_spall(cfg, spacing), cfg.sph.h_over_dx * spacing);
  }
}

// The incipient-spall velocity: the lowest impact speed at which the target spalls, found by
// bisection between the decks' 150 m/s (no spall) and 250 m/s (spall) to 5 m/s, at CI
// resolution and at the decks'. "Spalls": a target particle near the axis is fully damaged at
// the end of the run. At the lowest speed that spalls, the tension the pull-back measures must
// lie in the threshold band widened by the 10% uncertainty of the acoustic estimate (2.43 to
// 3.63 GPa), as at 250 m/s: the plates spall when the releases' tension first reaches the
// weakest thresholds (2.7 GPa), not by an artefact of the growth law.
TEST(SpallBenchmarkValidation, IncipientSpallVelocity) {
  for (const double spacing : {0.25e-3, 0.1e-3}) {
    const auto deck = benchmark_deck("spall_steel_plates_rz_250");
    auto at = [&](double speed) {
      auto cfg = deck;
      cfg.bodies[0].velocity[1] = speed;
      return run_spall(cfg, spacing);
    };
    double lo = 150.0, hi = 250.0;
    ASSERT_LT(at(lo).spall_depth, 0.0) << "150 m/s spalls at " << spacing;
    SpallResult upper = at(hi);
    ASSERT_GT(upper.spall_depth, 0.0) << "250 m/s does not spall at " << spacing;
    while (hi - lo > 5.0) {
      const double mid = 0.5 * (lo + hi);
      const SpallResult r = at(mid);
      if (r.spall_depth > 0.0) {
        hi = mid;
        upper = r;
      } else {
        lo = mid;
      }
    }
    std::printf("[measured] incipient spall at dx = %.2f mm: between %.2f and %.2f m/s; at "
                "%.2f m/s the pull-back gives %.3f GPa, full damage first at z = %.3f mm, %.2f%% "
                "of the target fully damaged\n",
                spacing * 1e3, lo, hi, hi, upper.strength / 1e9, upper.spall_depth * 1e3,
                100.0 * upper.target_mass_damaged);
    EXPECT_GT(upper.strength, 2.43e9) << spacing;
    EXPECT_LT(upper.strength, 3.63e9) << spacing;
  }
}
