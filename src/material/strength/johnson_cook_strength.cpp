#include "shard/material/strength/johnson_cook_strength.hpp"

#include <algorithm>
#include <cmath>

#include "shard/config/deck_reader.hpp"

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

JohnsonCookStrength::Parameters JohnsonCookStrength::read(const config::detail::TableReader& t) {
  using config::detail::at_least;
  using config::detail::greater_than;
  Parameters jc;
  jc.A = t.required_number("A", greater_than(0.0));
  jc.B = t.required_number("B", at_least(0.0));
  jc.n = t.required_number("n", at_least(0.0));
  jc.C = t.required_number("C", at_least(0.0));
  jc.m = t.required_number("m", greater_than(0.0));
  jc.reference_strain_rate =
      t.number_or("reference_strain_rate", jc.reference_strain_rate, greater_than(0.0));
  jc.room_temperature = t.number_or("room_temperature", jc.room_temperature, greater_than(0.0));
  jc.melt_temperature = t.required_number("melt_temperature", greater_than(0.0));
  if (!(jc.melt_temperature > jc.room_temperature)) {
    t.fail(*t.find("melt_temperature"),
           t.key_in("melt_temperature") + " must exceed room_temperature = " +
               config::detail::format_number(jc.room_temperature) + ", got " +
               config::detail::format_number(jc.melt_temperature));
  }
  jc.specific_heat = t.required_number("specific_heat", greater_than(0.0));
  return jc;
}

} // namespace shard::material
