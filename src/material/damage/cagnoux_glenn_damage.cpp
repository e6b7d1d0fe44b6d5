#include "shard/material/damage/cagnoux_glenn_damage.hpp"

#include <algorithm>
#include <cmath>

#include "shard/config/deck_reader.hpp"

namespace shard::material {

double glenn_chudnovsky_size(double sigma_c, double toughness, double rho, double E,
                             double strain_rate) {
  const double low_rate = 2.0 * toughness * toughness / (sigma_c * sigma_c);
  if (!(strain_rate > 0.0))
    return low_rate;
  const double c2 = E / rho;
  const double alpha = 3.0 * sigma_c * sigma_c / (rho * E);
  const double beta = 3.0 * toughness * toughness * strain_rate / (2.0 * rho * rho * c2);
  const double b = beta * std::pow(3.0 / alpha, 1.5);
  // s = (4/e) sqrt(alpha/3) sinh(asinh(b)/3) = low_rate * 3 sinh(asinh(b)/3) / b.
  return b > 1e-6 ? low_rate * 3.0 * std::sinh(std::asinh(b) / 3.0) / b : low_rate;
}

double freund_crack_speed(double terminal_speed, double threshold, double sigma_1) {
  return sigma_1 > threshold ? terminal_speed * (1.0 - threshold / sigma_1) : 0.0;
}

double crack_growth_length(double fragment_size, double particle_size) {
  return 0.5 * (particle_size > 0.0 ? std::min(fragment_size, particle_size) : fragment_size);
}

double CagnouxGlennDamage::advance(core::ParticleStore& s, std::size_t i,
                                   const DamageStep& step) const {
  double& D = s.damage[i];
  if (D >= 1.0)
    return std::numeric_limits<double>::infinity();
  // Onset and growth both need the intact material's stress at or above the particle's
  // threshold: cracks run while they are loaded, and stop where a neighbouring crack has
  // relieved the stress.
  const double sigma_1 =
      largest_principal_value(intact_stress(s, i, settings_.scale_shear_modulus));
  if (sigma_1 < s.fracture_threshold[i])
    return std::numeric_limits<double>::infinity();
  if (s.fragment_size[i] == 0.0)
    s.fragment_size[i] =
        glenn_chudnovsky_size(s.fracture_threshold[i], p_.fracture_toughness, s.rho[i],
                              young_modulus(s, i, step.shear_modulus), step.tensile_strain_rate);
  const double length = crack_growth_length(s.fragment_size[i], step.particle_size);
  const double speed =
      freund_crack_speed(settings_.crack_speed * s.cs[i], s.fracture_threshold[i], sigma_1);
  return grow_damage(D, speed / length, 1.0, settings_.crack_dimension, step);
}

CagnouxGlennDamage::Parameters CagnouxGlennDamage::read(const config::detail::TableReader& t,
                                                        const StrengthParameters&) {
  using config::detail::greater_than;
  using config::detail::interval;
  Parameters c;
  c.threshold_stress = t.required_number("threshold_stress", greater_than(0.0));
  c.threshold_variation = t.number_or(
      "threshold_variation", c.threshold_variation,
      interval(0.0, config::detail::Range::End::closed, 1.0, config::detail::Range::End::open));
  c.fracture_toughness = t.required_number("fracture_toughness", greater_than(0.0));
  return c;
}

} // namespace shard::material
