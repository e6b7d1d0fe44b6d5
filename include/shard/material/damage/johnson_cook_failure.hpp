#pragma once
// Johnson & Cook (1985, Eng. Fract. Mech. 21, 31) cumulative failure (theory manual, 13.4):
//   D = sum Delta eps_p / eps_f,
//   eps_f = (D1 + D2 exp(D3 sigma*)) (1 + D4 ln eps_dot*) (1 + D5 T*),
// with sigma* = sigma_m / sigma_eq = -p / sqrt(3 J2) the triaxiality (positive in tension, not
// clamped), eps_dot* = eps_dot / eps_dot_0 (the rate term is 1 for eps_dot* <= 1, as in the
// strength model) and T* = (T - T_room)/(T_melt - T_room) in [0, 1] (0 without a Johnson-Cook
// strength, which gives no temperature). eps_f <= 0, where a fit is extrapolated beyond its
// data, fails the particle at once.
#include "shard/material/damage/damage_model.hpp"

namespace shard::material {

// eps_f for the triaxiality, the strain rate (1/s) and the homologous temperature.
double johnson_cook_failure_strain(const config::JohnsonCookFailureParameters& p,
                                   double triaxiality, double strain_rate, double t_star);

class JohnsonCookFailure final : public DamageModel {
public:
  JohnsonCookFailure(const config::JohnsonCookFailureParameters& p,
                     const config::StrengthParameters& strength);
  double advance(core::ParticleStore& s, std::size_t i, const DamageStep& step) const override;

private:
  config::JohnsonCookFailureParameters p_;
  bool thermal_;
  double room_temperature_, melt_temperature_;
};

} // namespace shard::material
