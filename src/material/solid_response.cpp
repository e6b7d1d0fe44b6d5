#include "shard/material/solid_response.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "shard/material/damage/damage_model.hpp"
#include "shard/material/strength/afc_strength.hpp"

namespace shard::material {

SolidResponse::SolidResponse(const std::vector<config::Material>& materials) {
  for (const auto& m : materials) {
    models_.push_back(make_strength_model(m.strength));
    isentropes_.push_back(
        models_.back() != nullptr && models_.back()->has_temperature()
            ? std::make_unique<ReferenceIsentrope>(*make_equation_of_state(m.eos), m.eos.rho0)
            : nullptr);
    scaled_shear_modulus_.push_back(m.damage.scale_shear_modulus);
    couples_at_failure_.push_back(couples_at_failure(m.damage) ? 1 : 0);
    epsilon_.push_back(m.artificial_stress.epsilon);
    exponent_.push_back(m.artificial_stress.exponent);
    artificial_stress_ = artificial_stress_ || m.artificial_stress.epsilon > 0.0;
  }
}

double SolidResponse::shear_modulus(const core::ParticleStore& s, std::size_t i) const {
  const auto mat = static_cast<std::size_t>(s.material[i]);
  const double G = models_[mat]->shear_modulus();
  return scaled_shear_modulus_[mat] ? G * (1.0 - std::clamp(coupled_damage(s, i), 0.0, 1.0)) : G;
}

double SolidResponse::coupled_damage(const core::ParticleStore& s, std::size_t i) const {
  return material::coupled_damage(couples_at_failure_[static_cast<std::size_t>(s.material[i])] != 0,
                                  s.damage[i]);
}

void SolidResponse::longitudinal_sound_speed(core::ParticleStore& s) const {
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    const auto* model = models_[static_cast<std::size_t>(s.material[i])].get();
    if (model != nullptr)
      s.cs[i] = std::sqrt(s.cs[i] * s.cs[i] + 4.0 * model->shear_modulus() / (3.0 * s.rho[i]));
  }
}

void SolidResponse::plastic_return(core::ParticleStore& s, bool commit, double dt) const {
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    const auto mat = static_cast<std::size_t>(s.material[i]);
    const auto* model = models_[mat].get();
    if (model == nullptr)
      continue;
    const auto* isentrope = isentropes_[mat].get();
    const double T =
        model->temperature(isentrope != nullptr ? s.u[i] - isentrope->energy(s.rho[i]) : s.u[i]);
    s.temperature[i] = T;
    StrengthState state{s.plastic_strain[i], s.strain_rate[i], T, coupled_damage(s, i)};
    auto S = SymmetricTensor::load(&s.stress_deviator[i * 6]);
    if (model->invariant_dependent()) {
      state.pressure = s.p[i];
      state.cos_3theta = lode_cos_3theta(S);
    }
    const double dep = radial_return(S, model->yield_stress(state), shear_modulus(s, i));
    S.store(&s.stress_deviator[i * 6]);
    if (commit) {
      s.plastic_strain[i] += dep;
      s.plastic_strain_rate[i] = dt > 0.0 ? dep / dt : 0.0;
      if (model->invariant_dependent())
        model->commit_history({s.damage[i], s.compaction[i]}, state, s.rho[i], dep);
    }
  }
}

void SolidResponse::compute_artificial_stress(core::ParticleStore& s) const {
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    const double eps = epsilon_[static_cast<std::size_t>(s.material[i])];
    SymmetricTensor R;
    if (eps > 0.0) {
      const auto S = SymmetricTensor::load(&s.stress_deviator[i * 6]);
      Eigen::Matrix3d sigma;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          sigma(a, b) = S.at(a, b) - (a == b ? s.p[i] : 0.0);
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(sigma);
      Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) {
        const double sk = eig.eigenvalues()(k);
        if (sk > 0.0)
          r -= eps * sk / (s.rho[i] * s.rho[i]) * eig.eigenvectors().col(k) *
               eig.eigenvectors().col(k).transpose();
      }
      R = {{r(0, 0), r(1, 1), r(2, 2), r(0, 1), r(1, 2), r(0, 2)}};
    }
    R.store(&s.artificial_stress[i * 6]);
  }
}

void SolidResponse::stress_rate(core::ParticleStore& s,
                                const std::vector<double>& velocity_gradient) const {
  for (std::size_t i = 0; i < s.n_real(); ++i) {
    const auto* model = models_[static_cast<std::size_t>(s.material[i])].get();
    VelocityGradient L;
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b)
        L[a][b] = velocity_gradient[i * 9 + a * 3 + b];
    SymmetricTensor rate;
    if (model != nullptr) {
      s.strain_rate[i] = equivalent_strain_rate(strain_rate(L));
      // A fully damaged particle carries no deviatoric stress, unless its surface has a
      // residual strength.
      if (s.damage[i] < 1.0 || model->has_residual_strength())
        rate = jaumann_stress_rate(SymmetricTensor::load(&s.stress_deviator[i * 6]), L,
                                   shear_modulus(s, i));
    }
    rate.store(&s.dS_dt[i * 6]);
  }
}

} // namespace shard::material
