#pragma once
// Conserved totals of the real particles: mass, linear momentum, kinetic, internal and total
// energy. Summed in particle order; every rank holds every particle, so all ranks agree exactly.
#include <array>

#include "shard/core/particle_store.hpp"

namespace shard::analysis {

struct Totals {
  double mass = 0.0;
  std::array<double, 3> momentum{0, 0, 0};
  double momentum_scale = 0.0; // sum of |m v|, the scale of round-off in the momentum
  double kinetic = 0.0;
  double internal = 0.0;
  double total() const { return kinetic + internal; }
};

Totals totals(const core::ParticleStore& s);

} // namespace shard::analysis
