#pragma once
// Set-up checks: a deck whose bodies make a physically broken problem is refused before the run,
// with a DeckError at the offending [[body]] (file:line:col, exit status 2), instead of running
// silently wrong:
// - particles of two bodies closer than half the smaller spacing (the bodies overlap: coincident
//   particles and doubled mass);
// - particles behind a wall or symmetry plane (outside the material side of its normal);
// - a body wholly outside [sph] active_box (every particle inert after the first step);
// - a body with fewer than two particles across in a direction of the geometry (a spacing as
//   large as the body), where no SPH gradient exists.
#include "shard/config/config.hpp"
#include "shard/core/particle_store.hpp"

namespace shard::setup {

// `s`: the real particles of the whole problem as build_particles made them.
void check_setup(const config::Config& cfg, const core::ParticleStore& s);

} // namespace shard::setup
