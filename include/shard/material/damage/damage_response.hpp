#pragma once
// The damage of the materials of a run, applied to the particles, and its coupling back to the
// stress (seed 000; theory manual, section 13.5):
//   - the yield stress falls linearly to zero with D (StrengthModel::yield_stress);
//   - the shear modulus is constant, or G (1 - D) (`shear_modulus = "scaled"`);
//   - damaged material carries no tension: p < 0 becomes (1 - D) p;
//   - Johnson-Cook failure couples only at D = 1 (damage_model.hpp, coupled_damage);
//   - the deviatoric stress of a fully damaged particle is zero;
// and the separation of fully damaged particles: sum exclusion (a pair with a fully damaged
// member is left out of the sums when p_i + p_j < 0, so that it resists compression but not
// tension), or the smoothing length reduced to (1 - 0.2 D) h, at least 0.8 h.
#include <memory>
#include <vector>

#include "shard/config/config.hpp"
#include "shard/core/particle_store.hpp"
#include "shard/material/damage/damage_model.hpp"

namespace shard::material {

class DamageResponse {
public:
  DamageResponse(const config::Config& cfg, double kernel_support);

  bool any() const { return any_; }
  // Per material: whether its fully damaged particles leave the sums in tension.
  const std::vector<char>& sum_exclusion() const { return sum_exclusion_; }
  bool uses_sum_exclusion() const { return uses_sum_exclusion_; }

  // Real particles, after the equation of state: p < 0 -> (1 - D) p, D the coupled damage
  // (damage_model.hpp, coupled_damage).
  void reduce_tension(core::ParticleStore& s) const;
  // The factor on particle i's smoothing length (1 without smoothing-length separation).
  double smoothing_length_factor(const core::ParticleStore& s, std::size_t i) const;
  // Real particles, at the end of a step of length dt: grow D; zero S where D = 1. The velocity
  // gradient is 3 x 3 row-major per particle. Returns the smallest time-step limit of the
  // damage rates on this rank.
  double advance(core::ParticleStore& s, const std::vector<double>& velocity_gradient,
                 double dt) const;

private:
  double coupled(const core::ParticleStore& s, std::size_t i) const;

  std::vector<std::unique_ptr<DamageModel>> models_;
  std::vector<char> couples_at_failure_; // per material (coupled_damage)
  std::vector<double> shear_modulus_;
  std::vector<char> sum_exclusion_, smoothing_length_;
  double kernel_support_;
  double h_over_dx_;
  double damage_factor_;
  bool any_ = false, uses_sum_exclusion_ = false;
};

} // namespace shard::material
