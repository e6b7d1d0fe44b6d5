#pragma once
// Johnson-Cook flow stress (Johnson & Cook 1983, Proc. 7th Int. Symp. Ballistics, 541, eq. 1):
//   Y = (A + B ep^n) (1 + C ln(edot / edot0)) (1 - T*^m),  T* = (T - T_room)/(T_melt - T_room)
// with ep the equivalent plastic strain. Below edot0 the rate term is 1 (no softening for slow
// rates), T* < 0 counts as 0, and at T* >= 1 (melt) the strength is zero. The temperature comes
// from the specific internal energy above the reference isentrope, T = T_room + u_thermal / c_v:
// plastic work and shock dissipation (which the energy equation puts into u) heat the material,
// the reversible energy of compression does not.
#include "shard/config/config.hpp"
#include "shard/material/strength/strength_model.hpp"

namespace shard::material {

class JohnsonCookStrength final : public StrengthModel {
public:
  JohnsonCookStrength(double shear_modulus, const config::JohnsonCookParameters& p)
      : StrengthModel(shear_modulus), p_(p) {}
  double flow_stress(const StrengthState& state) const override;
  bool has_temperature() const override { return true; }
  double temperature(double u_thermal) const override;

private:
  config::JohnsonCookParameters p_;
};

} // namespace shard::material
