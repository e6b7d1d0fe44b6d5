#pragma once
// Johnson & Cook (1985, Eng. Fract. Mech. 21, 31) cumulative failure (theory manual, 13.4):
//   D = sum Delta eps_p / eps_f,
//   eps_f = (D1 + D2 exp(D3 sigma*)) (1 + D4 ln eps_dot*) (1 + D5 T*),
// with sigma* = sigma_m / sigma_eq = -p / sqrt(3 J2) the triaxiality (positive in tension, not
// clamped), eps_dot* = eps_dot / eps_dot_0 (the rate term is 1 for eps_dot* <= 1, as in the
// strength model) and T* = (T - T_room)/(T_melt - T_room) in [0, 1] (0 without a Johnson-Cook
// strength, which gives no temperature). eps_f <= 0, where a fit is extrapolated beyond its
// data, fails the particle at once.
#include <array>
#include <memory>
#include <string_view>

#include "shard/material/damage/damage_model.hpp"
#include "shard/material/strength/strength_models.hpp"

namespace shard::material {

// Johnson & Cook (1985) failure strain (deck damage type "johnson-cook").
struct JohnsonCookFailureParameters {
  double D1 = 0.0, D2 = 0.0, D3 = 0.0, D4 = 0.0, D5 = 0.0;
  double reference_strain_rate = 1.0; // 1/s, > 0 (default: the strength's, else 1)
};

// eps_f for the triaxiality, the strain rate (1/s) and the homologous temperature.
double johnson_cook_failure_strain(const JohnsonCookFailureParameters& p, double triaxiality,
                                   double strain_rate, double t_star);

class JohnsonCookFailure final : public DamageModel {
public:
  // The model's entry in the registry (damage_models.hpp) and its deck schema.
  using Parameters = JohnsonCookFailureParameters;
  static constexpr std::string_view deck_type = "johnson-cook";
  static constexpr std::array<std::string_view, 9> deck_keys{
      "type", "shear_modulus", "separation", "D1", "D2", "D3", "D4", "D5", "reference_strain_rate"};
  static constexpr bool crack_growth = false;
  static constexpr bool couples_at_failure = true;
  static Parameters read(const config::detail::TableReader& t, const StrengthParameters& strength);
  static std::unique_ptr<DamageModel> make(const DamageSettings&, const Parameters& p,
                                           const StrengthParameters& strength) {
    return std::make_unique<JohnsonCookFailure>(p, strength);
  }
  // No state beyond D (the failure indicator).
  static void add_fields(core::ParticleStore&, const Parameters&) {}

  JohnsonCookFailure(const JohnsonCookFailureParameters& p, const StrengthParameters& strength);
  double advance(core::ParticleStore& s, std::size_t i, const DamageStep& step) const override;

private:
  JohnsonCookFailureParameters p_;
  bool thermal_;
  double room_temperature_, melt_temperature_;
};

} // namespace shard::material
