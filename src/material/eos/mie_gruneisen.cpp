#include "shard/material/eos/mie_gruneisen.hpp"

#include <stdexcept>

#include "shard/config/deck_reader.hpp"

namespace shard::material {

// The sound speed is floored at this fraction of c0 (see AnalyticEquationOfState).
constexpr double cs_floor_fraction = 1e-3;

MieGruneisen::MieGruneisen(double rho0, const MieGruneisenParameters& params, double p_min)
    : AnalyticEquationOfState(p_min, cs_floor_fraction * params.c0), rho0_(rho0), m_(params) {
  if (!(rho0 > 0.0 && params.c0 > 0.0))
    throw std::invalid_argument("mie-gruneisen: rho0 and c0 must be positive");
  if (!(params.s1 >= 0.0 && params.gamma0 >= 0.0 && params.a >= 0.0))
    throw std::invalid_argument("mie-gruneisen: s1, gamma0 and a must be non-negative");
}

PressureDerivatives MieGruneisen::pressure(double rho, double u) const {
  const double mu = rho / rho0_ - 1.0;
  const double k = rho0_ * m_.c0 * m_.c0;
  // Thermal part (Gamma0 + a mu) rho0 e and its derivatives.
  const double gamma = m_.gamma0 + m_.a * mu;
  const double thermal = gamma * rho0_ * u;
  const double dthermal_drho = m_.a * u;
  if (mu <= 0.0) {
    return {k * mu + thermal, k / rho0_ + dthermal_drho, gamma * rho0_};
  }
  // Cold part k N/D^2 and d/dmu = k (N' D - 2 N D') / D^3.
  const double n = mu * (1.0 + (1.0 - 0.5 * m_.gamma0) * mu - 0.5 * m_.a * mu * mu);
  const double dn = 1.0 + (2.0 - m_.gamma0) * mu - 1.5 * m_.a * mu * mu;
  const double m1 = mu + 1.0;
  const double d =
      1.0 - (m_.s1 - 1.0) * mu - m_.s2 * mu * mu / m1 - m_.s3 * mu * mu * mu / (m1 * m1);
  // d/dmu mu^2/(mu+1) = (mu^2 + 2 mu)/(mu+1)^2, d/dmu mu^3/(mu+1)^2 = (mu^3 + 3 mu^2)/(mu+1)^3.
  const double dd = -(m_.s1 - 1.0) - m_.s2 * mu * (mu + 2.0) / (m1 * m1) -
                    m_.s3 * mu * mu * (mu + 3.0) / (m1 * m1 * m1);
  const double cold = k * n / (d * d);
  const double dcold_dmu = k * (dn * d - 2.0 * n * dd) / (d * d * d);
  return {cold + thermal, dcold_dmu / rho0_ + dthermal_drho, gamma * rho0_};
}

MieGruneisen::Parameters MieGruneisen::read(const config::detail::TableReader& eos) {
  using config::detail::at_least;
  using config::detail::greater_than;
  Parameters m;
  m.c0 = eos.required_number("c0", greater_than(0.0));
  m.s1 = eos.required_number("s1", at_least(0.0));
  m.s2 = eos.number_or("s2", m.s2);
  m.s3 = eos.number_or("s3", m.s3);
  m.gamma0 = eos.required_number("gamma0", at_least(0.0));
  m.a = eos.number_or("a", m.a, at_least(0.0));
  return m;
}

} // namespace shard::material
