#pragma once
// Failure detection: a state with non-finite values, non-positive density or smoothing length
// stops the run with a message naming the particles (id, position, material).
#include <stdexcept>
#include <string>

#include "shard/core/particle_store.hpp"

namespace shard::integrate {

class PhysicsFailure : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Throws PhysicsFailure describing up to five offending real particles.
void check_state(const core::ParticleStore& s);

} // namespace shard::integrate
