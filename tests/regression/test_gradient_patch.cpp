// Patch test of the velocity gradient behind the stress rate: a 3D block in a linear velocity
// field v = L x (L general: stretch, shear and spin) must get dS/dt = 2G dev(sym L) from zero
// stress. With the kernel-gradient correction this holds at every particle, free surfaces and
// corners included, to round-off; the standard form is right in the interior (to the lattice's
// kernel-moment error) and wrong near the surface, which is what the correction is for.
#include <gtest/gtest.h>

#include <mpi.h>

#include <cmath>
#include <cstdio>

#include "shard/app/simulation.hpp"
#include "shard/config/deck.hpp"
#include "shard/material/strength/symmetric_tensor.hpp"

#include "verification_support.hpp"

using namespace shard;

namespace {

struct PatchErrors {
  double interior = 0.0; // largest relative error, particles >= 2.5 h from every face
  double surface = 0.0;  // largest relative error, all particles
};

PatchErrors patch(bool correction) {
  auto cfg = config::parse_deck(std::string(R"(
[run]
title = "gradient patch test"
geometry = "3d"
end_time = 1.0
[sph]
kernel = "wendland-c2"
h_over_dx = 1.5
density = "continuity"
gradient_correction = )") + (correction ? "true" : "false") +
                                    R"(
[[material]]
name = "solid"
density = 1000.0
eos = { type = "mie-gruneisen", c0 = 1000.0, s1 = 0.0, gamma0 = 0.0 }
strength = { type = "elastic", shear_modulus = 1.0e9 }
[[body]]
material = "solid"
shape = { type = "box", min = [0.0, 0.0, 0.0], max = [1.0e-2, 1.0e-2, 1.0e-2] }
spacing = 1.0e-3
)",
                                "patch.toml");
  const double L[3][3] = {{0.10, 0.30, -0.20}, {0.05, -0.10, 0.40}, {0.20, 0.10, 0.15}};
  const auto sim = verification::rates_in_linear_field(cfg, L);
  const auto& s = sim->store();
  material::VelocityGradient grad{};
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b)
      grad[a][b] = L[a][b];
  const auto expected = material::strain_rate(grad).deviator();
  const double scale = 2.0e9 * std::sqrt(expected.double_dot(expected));
  PatchErrors e;
  const double h = 1.5e-3, margin = 2.5 * h;
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    double err = 0.0;
    for (int k = 0; k < 6; ++k)
      err = std::max(err,
                     std::abs(s.dS_dt[i * 6 + static_cast<std::size_t>(k)] - 2.0e9 * expected[k]) /
                         scale);
    bool inside = true;
    for (std::size_t a = 0; a < 3; ++a)
      inside = inside && s.x[i * 3 + a] > margin && s.x[i * 3 + a] < 1e-2 - margin;
    e.surface = std::max(e.surface, err);
    if (inside)
      e.interior = std::max(e.interior, err);
  }
  return e;
}

} // namespace

TEST(GradientPatch, CorrectedGradientIsExactEverywhere) {
  const auto corrected = patch(true);
  const auto standard = patch(false);
  std::printf("[measured] gradient patch: corrected max error %.1e (interior %.1e); standard "
              "interior %.1e, at the surface %.1e\n",
              corrected.surface, corrected.interior, standard.interior, standard.surface);
  EXPECT_LT(corrected.surface, 1e-12); // round-off: measured 7.6e-16 (2026-12)
  EXPECT_LT(standard.interior, 5e-3);  // the kernel moments: measured 3.3e-4 (2026-12); 10x
  EXPECT_GT(standard.surface, 0.1);    // the free surface's missing neighbours: measured 0.40
}
