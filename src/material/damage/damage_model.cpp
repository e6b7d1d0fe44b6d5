#include "shard/material/damage/damage_model.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace shard::material {

SymmetricTensor cauchy_stress(const core::ParticleStore& s, std::size_t i) {
  auto sigma = SymmetricTensor::load(&s.stress_deviator[i * 6]);
  for (int k = 0; k < 3; ++k)
    sigma[k] -= s.p[i];
  return sigma;
}

SymmetricTensor intact_stress(const core::ParticleStore& s, std::size_t i,
                              bool scale_shear_modulus) {
  const double D = s.damage[i];
  if (!(D < 1.0))
    return cauchy_stress(s, i);
  auto sigma = SymmetricTensor::load(&s.stress_deviator[i * 6]);
  if (scale_shear_modulus)
    for (int k = 0; k < 6; ++k)
      sigma[k] /= 1.0 - D;
  const double p = s.p[i] < 0.0 ? s.p[i] / (1.0 - D) : s.p[i];
  for (int k = 0; k < 3; ++k)
    sigma[k] -= p;
  return sigma;
}

double largest_principal_value(const SymmetricTensor& t) {
  Eigen::Matrix3d m;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      m(a, b) = t.at(a, b);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(m, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(2);
}

double young_modulus(const core::ParticleStore& s, std::size_t i, double shear_modulus) {
  const double G = shear_modulus;
  const double K = std::max(s.rho[i] * s.cs[i] * s.cs[i] - 4.0 * G / 3.0, 0.0);
  return 9.0 * K * G / (3.0 * K + G);
}

double grow_damage(double& D, double rate, double cap, int d, const DamageStep& step) {
  if (!(rate > 0.0))
    return std::numeric_limits<double>::infinity();
  const double root = std::pow(D, 1.0 / d);
  const double grown = std::pow(root + rate * step.dt, d);
  D = std::max(D, std::min({grown, cap, 1.0}));
  return step.damage_factor * (root + 0.1) / rate;
}

double coupled_damage(bool couples_at_failure, double D) {
  if (couples_at_failure)
    return D >= 1.0 ? 1.0 : 0.0;
  return D;
}

} // namespace shard::material
