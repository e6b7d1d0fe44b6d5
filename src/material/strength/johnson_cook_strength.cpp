#include "shard/material/strength/johnson_cook_strength.hpp"

#include <algorithm>
#include <cmath>

namespace shard::material {

double JohnsonCookStrength::flow_stress(const StrengthState& state) const {
  const double t_star =
      (state.temperature - p_.room_temperature) / (p_.melt_temperature - p_.room_temperature);
  if (t_star >= 1.0)
    return 0.0;
  const double thermal = t_star > 0.0 ? 1.0 - std::pow(t_star, p_.m) : 1.0;
  const double rate_ratio = state.strain_rate / p_.reference_strain_rate;
  const double rate = rate_ratio > 1.0 ? 1.0 + p_.C * std::log(rate_ratio) : 1.0;
  const double ep = std::max(state.plastic_strain, 0.0);
  const double hardening = p_.A + (ep > 0.0 ? p_.B * std::pow(ep, p_.n) : 0.0);
  return hardening * rate * thermal;
}

double JohnsonCookStrength::temperature(double u_thermal) const {
  return p_.room_temperature + u_thermal / p_.specific_heat;
}

} // namespace shard::material
