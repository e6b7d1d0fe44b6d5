#pragma once
// Problem setup: bodies of the deck become particles (lattice points inside each shape, with the
// body's material, density, velocity and internal energy), energy deposits are added, and each
// particle gets a 64-bit global id in body order. Lattice jitter depends only on (seed, id).
#include "shard/config/config.hpp"
#include "shard/core/particle_store.hpp"

namespace shard::setup {

// Fill the store with the real particles of the problem; smoothing lengths are set to
// h_over_dx (m/rho)^(1/d).
void build_particles(const config::Config& cfg, core::ParticleStore& s);

// A uniform deviate in [0, 1) that depends only on (seed, id, stream): counter-based, so the
// same particle draws the same numbers on any rank count and in any order.
double counter_uniform(std::uint64_t seed, std::int64_t id, std::uint64_t stream);

} // namespace shard::setup
