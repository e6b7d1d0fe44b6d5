#include "shard/material/damage/johnson_cook_failure.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "shard/config/deck_reader.hpp"

namespace shard::material {

namespace {

// The Johnson-Cook strength constants whose temperatures scale T* (the defaults, unused, for
// other strength models).
JohnsonCookParameters thermal_constants(const StrengthParameters& strength) {
  const auto* jc = std::get_if<JohnsonCookParameters>(&strength.model);
  return jc ? *jc : JohnsonCookParameters{};
}

} // namespace

double johnson_cook_failure_strain(const JohnsonCookFailureParameters& p, double triaxiality,
                                   double strain_rate, double t_star) {
  const double rate_ratio = strain_rate / p.reference_strain_rate;
  const double rate = rate_ratio > 1.0 ? 1.0 + p.D4 * std::log(rate_ratio) : 1.0;
  return (p.D1 + p.D2 * std::exp(p.D3 * triaxiality)) * rate * (1.0 + p.D5 * t_star);
}

JohnsonCookFailure::JohnsonCookFailure(const JohnsonCookFailureParameters& p,
                                       const StrengthParameters& strength)
    : p_(p), thermal_(std::holds_alternative<JohnsonCookParameters>(strength.model)),
      room_temperature_(thermal_constants(strength).room_temperature),
      melt_temperature_(thermal_constants(strength).melt_temperature) {}

double JohnsonCookFailure::advance(core::ParticleStore& s, std::size_t i,
                                   const DamageStep& step) const {
  double& D = s.damage[i];
  const double dep = s.plastic_strain_rate[i] * step.dt;
  if (D >= 1.0 || !(dep > 0.0))
    return std::numeric_limits<double>::infinity();
  const double sigma_eq = SymmetricTensor::load(&s.stress_deviator[i * 6]).von_mises();
  const double triaxiality = sigma_eq > 0.0 ? -s.p[i] / sigma_eq : 0.0;
  const double t_star = thermal_ ? std::clamp((s.temperature[i] - room_temperature_) /
                                                  (melt_temperature_ - room_temperature_),
                                              0.0, 1.0)
                                 : 0.0;
  const double eps_f = johnson_cook_failure_strain(p_, triaxiality, s.strain_rate[i], t_star);
  D = eps_f > 0.0 ? std::min(1.0, D + dep / eps_f) : 1.0;
  return std::numeric_limits<double>::infinity();
}

JohnsonCookFailure::Parameters JohnsonCookFailure::read(const config::detail::TableReader& t,
                                                        const StrengthParameters& strength) {
  Parameters j;
  j.D1 = t.required_number("D1");
  j.D2 = t.required_number("D2");
  j.D3 = t.required_number("D3");
  j.D4 = t.required_number("D4");
  j.D5 = t.required_number("D5");
  if (const auto* jc = std::get_if<JohnsonCookParameters>(&strength.model))
    j.reference_strain_rate = jc->reference_strain_rate;
  j.reference_strain_rate = t.number_or("reference_strain_rate", j.reference_strain_rate,
                                        config::detail::greater_than(0.0));
  if (!(j.D1 + j.D2 > 0.0)) {
    t.fail(*t.find("D2"), "[material.damage] D1 + D2 (the failure strain at zero triaxiality) "
                          "must be positive, got " +
                              config::detail::format_number(j.D1 + j.D2));
  }
  return j;
}

} // namespace shard::material
