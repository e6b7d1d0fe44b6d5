#include "shard/material/strength/afc_strength.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shard/config/deck_reader.hpp"

namespace shard::material {

double willam_warnke(double theta, double psi) {
  const double c = std::cos(theta), a = 1.0 - psi * psi, b = 2.0 * psi - 1.0;
  const double num =
      2.0 * a * c + b * std::sqrt(std::max(4.0 * a * c * c + 5.0 * psi * psi - 4.0 * psi, 0.0));
  return num / (4.0 * a * c * c + b * b);
}

double lode_cos_3theta(const SymmetricTensor& S) {
  const double J2 = S.j2();
  if (!(J2 > 0.0))
    return -1.0;
  const double J3 = S.at(0, 0) * (S.at(1, 1) * S.at(2, 2) - S.at(1, 2) * S.at(2, 1)) -
                    S.at(0, 1) * (S.at(1, 0) * S.at(2, 2) - S.at(1, 2) * S.at(2, 0)) +
                    S.at(0, 2) * (S.at(1, 0) * S.at(2, 1) - S.at(1, 1) * S.at(2, 0));
  return std::clamp(1.5 * std::sqrt(3.0) * J3 / std::pow(J2, 1.5), -1.0, 1.0);
}

AfcStrength::AfcStrength(double shear_modulus, const AfcStrengthParameters& p)
    : StrengthModel(shear_modulus), p_(p), pressure_(p.rho0, p.eos) {}

double AfcStrength::flow_stress(const StrengthState& state) const {
  const double D = std::clamp(state.damage, 0.0, 1.0);
  const double log_rate = std::log(std::max(state.strain_rate, 1.0));
  const double rate = 1.0 + p_.C3 * log_rate + p_.C11 * log_rate * log_rate;
  const double I1 = std::max(-state.pressure, -p_.p_lock);
  double surface = 0.0;
  if (I1 < 0.0) {
    const double theta = std::acos(std::clamp(state.cos_3theta, -1.0, 1.0)) / 3.0;
    surface = (p_.C1 - (p_.C2 + (p_.C1 - p_.C2) * D) * std::exp(p_.An * I1) - p_.C4 * I1) * rate *
              willam_warnke(theta, p_.extension_ratio);
  } else {
    const double t_max = p_.eos.t_max;
    surface = (p_.C1 - p_.C2) * (1.0 - D) * rate * (t_max - I1) / t_max;
  }
  return std::max(surface, 0.0);
}

void AfcStrength::commit_history(StrengthHistory history, const StrengthState& state, double rho,
                                 double dep) const {
  const double mu = rho / pressure_.rho0() - 1.0;
  double dmu_p = 0.0;
  if (mu > history.compaction) {
    dmu_p = std::max(pressure_.plastic_volumetric_strain(mu) -
                         pressure_.plastic_volumetric_strain(history.compaction),
                     0.0);
    history.compaction = mu;
  }
  const double I1 = -state.pressure;
  const double dD = dep / std::max(-I1 * p_.D1, 0.01) + dmu_p / (1.5 * p_.eos.mu_lock);
  history.damage = std::min(1.0, history.damage + dD);
}

AfcStrength::Parameters AfcStrength::read(const config::detail::TableReader& t) {
  using config::detail::greater_than;
  using config::detail::interval;
  constexpr auto closed_end = config::detail::Range::End::closed;
  Parameters a;
  a.C1 = t.required_number("C1", greater_than(0.0));
  a.C2 = t.required_number("C2", interval(0.0, closed_end, a.C1, closed_end));
  a.C3 = t.required_number("C3");
  a.C4 = t.required_number("C4", config::detail::at_least(0.0));
  a.C11 = t.required_number("C11");
  a.An = t.required_number("An", greater_than(0.0));
  a.p_lock = t.required_number("p_lock", greater_than(0.0));
  a.extension_ratio =
      t.number_or("extension_ratio", a.extension_ratio, interval(0.5, closed_end, 1.0, closed_end));
  a.D1 = t.required_number("D1", greater_than(0.0));
  return a;
}

} // namespace shard::material
