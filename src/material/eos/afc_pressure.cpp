#include "shard/material/eos/afc_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "shard/config/deck_reader.hpp"

namespace shard::material {

AfcPressure::AfcPressure(double rho0, const AfcEosParameters& p)
    : rho0_(rho0), p_(p), k_elastic_(p.p_crush / p.mu_crush), k_lock_(p.k_lock),
      p_lock_(std::max(p.p_crush, cubic(p.mu_lock))) {}

double AfcPressure::cubic(double mu) const {
  return ((p_.K3 * mu + p_.K2) * mu + p_.K1) * mu;
}

double AfcPressure::loading_pressure(double mu) const {
  if (mu <= p_.mu_crush)
    return k_elastic_ * mu;
  if (mu <= p_.mu_lock)
    return std::max(p_.p_crush, cubic(mu));
  return p_lock_ + k_lock_ * (mu - p_.mu_lock);
}

double AfcPressure::unloading_modulus(double mu_max) const {
  if (mu_max <= p_.mu_crush)
    return k_elastic_;
  if (mu_max >= p_.mu_lock)
    return k_lock_;
  const double f = (mu_max - p_.mu_crush) / (p_.mu_lock - p_.mu_crush);
  return k_elastic_ + f * (k_lock_ - k_elastic_);
}

double AfcPressure::plastic_volumetric_strain(double mu_max) const {
  if (mu_max <= p_.mu_crush)
    return 0.0;
  return mu_max - loading_pressure(mu_max) / unloading_modulus(mu_max);
}

double AfcPressure::pressure(double mu, double mu_max) const {
  const double P = mu >= mu_max
                       ? loading_pressure(mu)
                       : loading_pressure(mu_max) - unloading_modulus(mu_max) * (mu_max - mu);
  return std::max(P, -p_.t_max);
}

EosState AfcPressure::evaluate(double rho, double u) const {
  return evaluate_compacted(rho, u, rho / rho0_ - 1.0);
}

// The sound speed is that of the elastic unloading, c^2 = K_u / rho0 (dP/drho = K / rho0): the
// fastest signal, also in the crushing zone where the loading curve is soft or flat.
EosState AfcPressure::evaluate_compacted(double rho, double /*u*/, double mu_max) const {
  const double mu = rho / rho0_ - 1.0;
  const double m = std::max(mu_max, 0.0);
  return {pressure(mu, m), std::sqrt(unloading_modulus(m) / rho0_)};
}

AfcPressure::Parameters AfcPressure::read(const config::detail::TableReader& eos) {
  using config::detail::at_least;
  using config::detail::greater_than;
  Parameters a;
  a.p_crush = eos.required_number("p_crush", greater_than(0.0));
  a.mu_crush = eos.required_number("mu_crush", greater_than(0.0));
  a.mu_lock = eos.required_number("mu_lock", greater_than(a.mu_crush));
  a.K1 = eos.required_number("K1");
  a.K2 = eos.required_number("K2");
  a.K3 = eos.required_number("K3");
  a.t_max = eos.required_number("t_max", greater_than(0.0));
  // The locked (fully compacted) material is the solid without its pores: it cannot be softer
  // than the porous elastic concrete, Ke = p_crush / mu_crush.
  const double k_elastic = a.p_crush / a.mu_crush;
  a.k_lock = eos.required_number("k_lock", at_least(k_elastic));
  return a;
}

} // namespace shard::material
