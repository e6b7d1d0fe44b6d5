// Taylor bar (3D): the OFHC copper cylinder of inputs/validation/taylor_bar_3d.toml (25.4 mm
// long, 7.6 mm across, 190 m/s onto a rigid frictionless anvil) at three resolutions, 10, 15
// and 20 particles across. Reported against the cylinder-impact test of Johnson & Cook (1983):
// the final length and the diameter of the footprint (the impact face). Checked: the bar has
// stopped but for its elastic rebound (mean axial speed below 5% of the impact speed; the
// rebound is about Y / (rho c_L) = 7 m/s), total energy within 1e-3, the final length between
// 60% and 80% of the initial one and the footprint within 15% of the test's at every resolution.
// A validation run (tools/validate), too long for CI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "verification_support.hpp"

using namespace shard;

namespace {

struct Shape {
  double length = 0.0;    // m, extent along z, plus one spacing (the particles' own size)
  double footprint = 0.0; // m, diameter of the bottom layer
  double vz = 0.0;        // m/s, mean axial velocity
};

Shape shape_of(const verification::Run& run, double dx) {
  Shape s;
  double zmin = 1e300, zmax = -1e300;
  const std::size_t n = run.id.size();
  for (std::size_t i = 0; i < n; ++i) {
    zmin = std::min(zmin, run.x[3 * i + 2]);
    zmax = std::max(zmax, run.x[3 * i + 2]);
    s.vz += run.v[3 * i + 2] / static_cast<double>(n);
  }
  s.length = zmax - zmin + dx;
  double rmax = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (run.x[3 * i + 2] < zmin + dx)
      rmax = std::max(rmax, std::hypot(run.x[3 * i], run.x[3 * i + 1]));
  s.footprint = 2.0 * rmax + dx;
  return s;
}

} // namespace

TEST(TaylorBarValidation, ThreeResolutions) {
  // Johnson & Cook (1983), OFHC copper at 190 m/s, as quoted in later comparisons of the test
  // (the 1983 paper shows the profiles as figures).
  constexpr double l0 = 25.4e-3, test_length = 16.2e-3, test_footprint = 13.5e-3;
  for (const int across : {10, 15, 20}) {
    auto cfg = verification::validation_deck("taylor_bar_3d");
    const double dx = 2.0 * cfg.bodies[0].shape.radius / across;
    cfg.bodies[0].spacing = dx;
    const auto run = verification::run(cfg);
    const auto s = shape_of(run, dx);
    std::printf("[measured] taylor_bar_3d, %d across (%zu particles, %lld steps): final length "
                "%.2f mm (test %.1f mm, %+.1f%%), footprint %.2f mm (test %.1f mm, %+.1f%%), "
                "mean v_z %.2f m/s, energy error %.2e\n",
                across, run.id.size(), static_cast<long long>(run.summary.steps), 1e3 * s.length,
                1e3 * test_length, 100.0 * (s.length / test_length - 1.0), 1e3 * s.footprint,
                1e3 * test_footprint, 100.0 * (s.footprint / test_footprint - 1.0), s.vz,
                run.summary.energy_error);
    // Measured (2026-12) at 10, 15, 20 across: v_z 0.61, -0.52, -2.22 m/s; energy error 1.2e-4,
    // 8.9e-5, 6.3e-5; length 0.73, 0.72, 0.70 l0; footprint -8.2%, -7.8%, +6.1%. The footprint,
    // the widest particle of the bottom layer plus one spacing, is coarse: one spacing is 6% of
    // it at 10 across.
    EXPECT_LT(std::abs(s.vz), 0.05 * 190.0);
    EXPECT_LT(run.summary.energy_error, 1e-3);
    EXPECT_GT(s.length, 0.6 * l0);
    EXPECT_LT(s.length, 0.8 * l0);
    EXPECT_NEAR(s.footprint / test_footprint, 1.0, 0.15);
  }
}
