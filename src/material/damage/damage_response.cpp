#include "shard/material/damage/damage_response.hpp"

#include <algorithm>
#include <limits>

namespace shard::material {

DamageResponse::DamageResponse(const config::Config& cfg, double kernel_support)
    : kernel_support_(kernel_support), h_over_dx_(cfg.sph.h_over_dx),
      damage_factor_(cfg.time.damage_factor) {
  for (const auto& m : cfg.materials) {
    models_.push_back(make_damage_model(m.damage, m.strength));
    couples_at_failure_.push_back(couples_at_failure(m.damage) ? 1 : 0);
    shear_modulus_.push_back(m.strength.shear_modulus);
    sum_exclusion_.push_back(m.damage.separation == config::Separation::sum_exclusion);
    smoothing_length_.push_back(m.damage.separation == config::Separation::smoothing_length);
    any_ = any_ || models_.back() != nullptr;
    uses_sum_exclusion_ = uses_sum_exclusion_ || sum_exclusion_.back() != 0;
  }
}

double DamageResponse::coupled(const core::ParticleStore& s, std::size_t i) const {
  return coupled_damage(couples_at_failure_[static_cast<std::size_t>(s.material[i])] != 0,
                        s.damage[i]);
}

void DamageResponse::reduce_tension(core::ParticleStore& s) const {
  for (std::size_t i = 0; i < s.n_real(); ++i)
    if (s.p[i] < 0.0 && models_[static_cast<std::size_t>(s.material[i])] != nullptr)
      s.p[i] *= 1.0 - coupled(s, i);
}

double DamageResponse::smoothing_length_factor(const core::ParticleStore& s, std::size_t i) const {
  return smoothing_length_[static_cast<std::size_t>(s.material[i])] != 0
             ? 1.0 - 0.2 * std::clamp(coupled(s, i), 0.0, 1.0)
             : 1.0;
}

double DamageResponse::advance(core::ParticleStore& s, const std::vector<double>& velocity_gradient,
                               double dt) const {
  double dt_limit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    const auto mat = static_cast<std::size_t>(s.material[i]);
    const auto* model = models_[mat].get();
    if (model == nullptr || s.active[i] == 0.0)
      continue;
    VelocityGradient L;
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b)
        L[a][b] = velocity_gradient[i * 9 + a * 3 + b];
    DamageStep step;
    step.dt = dt;
    step.support_radius = kernel_support_ * s.h[i];
    // The spacing of the particle's lattice: its smoothing length without the separation's
    // shrinking, over h / dx.
    step.particle_size = s.h[i] / (h_over_dx_ * smoothing_length_factor(s, i));
    step.shear_modulus = shear_modulus_[mat];
    step.tensile_strain_rate = largest_principal_value(strain_rate(L));
    step.damage_factor = damage_factor_;
    dt_limit = std::min(dt_limit, model->advance(s, i, step));
    if (s.damage[i] >= 1.0) {
      std::fill_n(&s.stress_deviator[i * 6], 6, 0.0);
      if (s.p[i] < 0.0)
        s.p[i] = 0.0;
    }
  }
  return dt_limit;
}

} // namespace shard::material
