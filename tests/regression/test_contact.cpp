// Contact between bodies: two elastic copper blocks meet head-on at +-10 m/s. Joined through
// the SPH sums they cannot come apart again (the interface carries tension as any interior
// plane would); with [contact] they interact only through the penalty force, bounce and
// separate with their velocities reversed (less the energy that stays in the blocks'
// vibrations and that the pair viscosity turns into heat), momentum exact. With friction, an
// oblique collision transfers tangential momentum mu times the normal one while the blocks
// slide (and none without: the force acts along the interface normal, not along the pair).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "shard/config/deck.hpp"
#include "verification_support.hpp"

using namespace shard;

namespace {

std::string blocks(double vt, const std::string& contact) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"(
[run]
title = "two blocks"
geometry = "2d"
end_time = 4.0e-6
[sph]
kernel = "wendland-c2"
h_over_dx = 1.5
density = "continuity"
artificial_viscosity = { alpha = 0.5, beta = 1.0 }
%s
[[material]]
name = "copper"
density = 8930.0
eos = { type = "mie-gruneisen", c0 = 3940.0, s1 = 1.49, gamma0 = 2.0 }
strength = { type = "elastic", shear_modulus = 45.0e9 }
[[body]]
material = "copper"
shape = { type = "rectangle", min = [-2.0e-3, 0.0], max = [0.0, 2.0e-3] }
spacing = 1.0e-4
velocity = [10.0, %.17g]
[[body]]
material = "copper"
shape = { type = "rectangle", min = [0.0, 0.0], max = [2.0e-3, 2.0e-3] }
spacing = 1.0e-4
velocity = [-10.0, %.17g]
)",
                contact.c_str(), vt, -vt);
  return buf;
}

struct Outcome {
  double v_left = 0.0, v_right = 0.0; // mean x velocities
  double p_y_left = 0.0;              // y momentum of the left block, kg m/s
  double gap = 0.0;                   // smallest x gap between the blocks
  double px = 0.0;                    // total x momentum
};

Outcome outcome(const verification::Run& run, double m) {
  Outcome o;
  double min_right = 1e300, max_left = -1e300;
  int nl = 0, nr = 0;
  for (std::size_t i = 0; i < run.id.size(); ++i) {
    // Ids follow the bodies: the left block first, both have the same count.
    const bool left = run.id[i] < static_cast<std::int64_t>(run.id.size() / 2);
    const double x = run.x[2 * i], vx = run.v[2 * i], vy = run.v[2 * i + 1];
    o.px += m * vx;
    if (left) {
      o.v_left += vx;
      o.p_y_left += m * vy;
      max_left = std::max(max_left, x);
      ++nl;
    } else {
      o.v_right += vx;
      min_right = std::min(min_right, x);
      ++nr;
    }
  }
  o.v_left /= nl;
  o.v_right /= nr;
  o.gap = min_right - max_left;
  return o;
}

} // namespace

TEST(Contact, BlocksBounceApartOnlyWithContact) {
  const double m = 8930.0 * 1e-8;
  const auto joined = verification::run(config::parse_deck(blocks(0.0, ""), "joined.toml"));
  const auto apart =
      verification::run(config::parse_deck(blocks(0.0, "[contact]\nstiffness = 1.0"), "c.toml"));
  const auto j = outcome(joined, m), c = outcome(apart, m);
  // Joined, the blocks vibrate as one body: their mean velocities at the end are a phase of the
  // vibration, and are not reported.
  std::printf("[measured] contact: without, gap %.2f dx; with, block velocities %.2f / %.2f m/s, "
              "gap %.2f dx, momentum %.1e, energy error %.2e\n",
              j.gap / 1e-4, c.v_left, c.v_right, c.gap / 1e-4, c.px, apart.summary.energy_error);
  EXPECT_LT(j.gap, 1.05e-4); // joined: the interface stays at the lattice spacing
  EXPECT_LT(c.v_left, -5.0); // rebound: velocities reversed
  EXPECT_GT(c.v_right, 5.0);
  EXPECT_GT(c.gap, 1.2e-4);         // separating
  EXPECT_LT(std::abs(c.px), 1e-12); // pair forces are equal and opposite (measured 2e-16 kg m/s)
  EXPECT_LT(apart.summary.energy_error, 1e-2); // measured 5.0e-3 (2026-12)
}

TEST(Contact, FrictionIsMuTimesTheNormalImpulse) {
  const double m = 8930.0 * 1e-8, mu = 0.1;
  const auto run = verification::run(
      config::parse_deck(blocks(30.0, "[contact]\nfriction = " + std::to_string(mu)), "f.toml"));
  const auto o = outcome(run, m);
  const double n_left = 400.0 * m;               // particles per block times mass
  const double dpn = n_left * (10.0 - o.v_left); // normal impulse on the right block's partner
  const double dpt = n_left * 30.0 - o.p_y_left;
  std::printf("[measured] contact friction %.2f: Delta p_n %.4g, Delta p_t %.4g kg m/s, ratio "
              "%.4f\n",
              mu, dpn, dpt, dpt / dpn);
  // Within 5%: the interface normal tilts at the blocks' corners (measured -4.1%, 2026-12).
  EXPECT_NEAR(dpt / dpn, mu, 0.05 * mu);
}
