#include "shard/material/eos/us_up.hpp"

#include <stdexcept>

#include "shard/config/deck_reader.hpp"

namespace shard::material {

// The sound speed is floored at this fraction of c0 (see AnalyticEquationOfState).
constexpr double cs_floor_fraction = 1e-3;

UsUp::UsUp(double rho0, const UsUpParameters& params, double p_min)
    : AnalyticEquationOfState(p_min, cs_floor_fraction * params.c0), rho0_(rho0), m_(params) {
  if (!(rho0 > 0.0 && params.c0 > 0.0))
    throw std::invalid_argument("us-up: rho0 and c0 must be positive");
  if (!(params.s >= 0.0 && params.gamma0 >= 0.0))
    throw std::invalid_argument("us-up: s and gamma0 must be non-negative");
}

PressureDerivatives UsUp::pressure(double rho, double u) const {
  const double eta = 1.0 - rho0_ / rho;
  const double deta_drho = rho0_ / (rho * rho);
  const double k = rho0_ * m_.c0 * m_.c0;
  const double g = m_.gamma0 * rho0_; // Gamma rho
  double p_h = k * eta, dp_h = k, e_h = 0.0, de_h = 0.0;
  if (eta > 0.0) {
    const double q = 1.0 - m_.s * eta;
    p_h = k * eta / (q * q);
    dp_h = k * (1.0 + m_.s * eta) / (q * q * q); // dp_H/deta
    e_h = p_h * eta / (2.0 * rho0_);
    de_h = (dp_h * eta + p_h) / (2.0 * rho0_);
  }
  return {p_h + g * (u - e_h), (dp_h - g * de_h) * deta_drho, g};
}

UsUp::Parameters UsUp::read(const config::detail::TableReader& eos) {
  using config::detail::at_least;
  using config::detail::greater_than;
  Parameters m;
  m.c0 = eos.required_number("c0", greater_than(0.0));
  m.s = eos.required_number("s", at_least(0.0));
  m.gamma0 = eos.required_number("gamma0", at_least(0.0));
  return m;
}

} // namespace shard::material
