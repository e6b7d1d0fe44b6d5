#pragma once
// Johnson-Cook flow stress (Johnson & Cook 1983, Proc. 7th Int. Symp. Ballistics, 541, eq. 1):
//   Y = (A + B ep^n) (1 + C ln(edot / edot0)) (1 - T*^m),  T* = (T - T_room)/(T_melt - T_room)
// with ep the equivalent plastic strain. Below edot0 the rate term is 1 (no softening for slow
// rates), T* < 0 counts as 0, and at T* >= 1 (melt) the strength is zero. The temperature comes
// from the specific internal energy above the reference isentrope, T = T_room + u_thermal / c_v:
// plastic work and shock dissipation (which the energy equation puts into u) heat the material,
// the reversible energy of compression does not.
#include <array>
#include <memory>
#include <string_view>

#include "shard/material/strength/strength_model.hpp"

namespace shard::config::detail {
class TableReader;
}

namespace shard::material {

// Deck strength type "johnson-cook".
struct JohnsonCookParameters {
  double A = 0.0;                     // Pa, yield stress at zero plastic strain, > 0
  double B = 0.0;                     // Pa, hardening modulus, >= 0
  double n = 0.0;                     // hardening exponent, >= 0
  double C = 0.0;                     // strain-rate coefficient, >= 0
  double m = 1.0;                     // thermal-softening exponent, > 0
  double reference_strain_rate = 1.0; // 1/s, > 0
  double room_temperature = 294.0;    // K, also the temperature at u = 0, > 0
  double melt_temperature = 0.0;      // K, > room_temperature
  double specific_heat = 0.0;         // J/(kg K), > 0
};

class JohnsonCookStrength final : public StrengthModel {
public:
  // The model's entry in the registry (strength_models.hpp) and its deck schema.
  using Parameters = JohnsonCookParameters;
  static constexpr std::string_view deck_type = "johnson-cook";
  static constexpr std::array<std::string_view, 11> deck_keys{"type",
                                                              "shear_modulus",
                                                              "A",
                                                              "B",
                                                              "n",
                                                              "C",
                                                              "m",
                                                              "reference_strain_rate",
                                                              "room_temperature",
                                                              "melt_temperature",
                                                              "specific_heat"};
  static Parameters read(const config::detail::TableReader& strength);
  static std::unique_ptr<StrengthModel> make(double shear_modulus, const Parameters& p) {
    return std::make_unique<JohnsonCookStrength>(shear_modulus, p);
  }

  JohnsonCookStrength(double shear_modulus, const JohnsonCookParameters& p)
      : StrengthModel(shear_modulus), p_(p) {}
  double flow_stress(const StrengthState& state) const override;
  bool has_temperature() const override { return true; }
  double temperature(double u_thermal) const override;

private:
  JohnsonCookParameters p_;
};

} // namespace shard::material
