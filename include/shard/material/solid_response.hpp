#pragma once
// The response of the solid materials of a run, applied to the particles: the deviatoric
// stress rate, the plastic return with its strain and heating, the longitudinal sound speed,
// and the artificial stress. One strength model per material (none for hydrodynamic ones).
#include <memory>
#include <vector>

#include "shard/config/config.hpp"
#include "shard/core/particle_store.hpp"
#include "shard/material/eos/reference_isentrope.hpp"
#include "shard/material/strength/strength_model.hpp"

namespace shard::material {

class SolidResponse {
public:
  explicit SolidResponse(const std::vector<config::Material>& materials);

  bool artificial_stress() const { return artificial_stress_; }
  // n of f_ij^n per material.
  const std::vector<double>& artificial_stress_exponents() const { return exponent_; }

  // Real particles [0, n): the sound speed becomes the longitudinal one,
  // c_L^2 = c_EOS^2 + 4 G / (3 rho), for materials with strength.
  void longitudinal_sound_speed(core::ParticleStore& s) const;
  // Real particles: temperature from u above the material's reference isentrope, yield stress from
  // (plastic strain, strain rate, temperature, damage), radial return of the deviatoric stress.
  // With `commit`, the plastic strain grows by the return's increment and the plastic strain rate
  // is that increment over dt; without, the state is a prediction and only the stress is returned.
  void plastic_return(core::ParticleStore& s, bool commit, double dt) const;
  // Real particles: the artificial stress R_i = sum_k r_k n_k n_k^T over the principal
  // stresses sigma_k (directions n_k) of sigma = S - p I, with r_k = -eps sigma_k / rho^2 for
  // sigma_k > 0 and 0 otherwise (Gray, Monaghan & Swift 2001, eq. 13).
  void compute_artificial_stress(core::ParticleStore& s) const;
  // Real particles: dS/dt (Jaumann rate) and the equivalent strain rate from the velocity
  // gradient (3 x 3 row-major per particle); zero for hydrodynamic materials.
  void stress_rate(core::ParticleStore& s, const std::vector<double>& velocity_gradient) const;

private:
  // G of particle i: the material's, or G (1 - D) where the damage scales it.
  double shear_modulus(const core::ParticleStore& s, std::size_t i) const;
  // The damage particle i's strength is coupled to (damage_model.hpp, coupled_damage).
  double coupled_damage(const core::ParticleStore& s, std::size_t i) const;

  std::vector<std::unique_ptr<StrengthModel>> models_;
  // The reference isentrope of the materials whose strength depends on the temperature.
  std::vector<std::unique_ptr<ReferenceIsentrope>> isentropes_;
  std::vector<char> scaled_shear_modulus_;
  std::vector<char> couples_at_failure_; // per material (coupled_damage)
  std::vector<double> epsilon_, exponent_;
  bool artificial_stress_ = false;
};

} // namespace shard::material
