#pragma once
// The strength surface and damage of the Advanced Fundamental Concrete (AFC) model as seed 002
// (Nordendale et al. 2016, section 2.2-2.3, eqs. 5, 6, 9) gives them, with the seed's signs:
// P positive in compression and I1 = -P (the seed's I1 is the mean stress, not the trace).
//   compression (I1 < 0):  sigma_max = [C1 - (C2 + (C1 - C2) D) exp(An I1) - C4 I1] F(rate)
//   R(theta) tension (I1 >= 0):     sigma_max = (C1 - C2)(1 - D) F(rate) (T_max - I1) / T_max
// with the Huh-Kang rate factor F = 1 + C3 ln e* + C11 (ln e*)^2, e* = max(e / (1 1/s), 1), the
// Willam-Warnke Lode factor R (1 on the compression meridian, psi = extension_ratio on the
// extension meridian), sigma_max >= 0, and I1 >= -p_lock (Shard's reading of Table 1's "failure
// surface constant" P_lock: the surface stops rising beyond it). sigma_max bounds the von Mises
// stress sqrt(3 J2) (q of the triaxial tests, eqs. 7-8); the deviator returns radially onto it.
//   damage (eq. 9):  D += Delta eps_p / max(-I1 D1, 0.01) + Delta mu_p / (1.5 mu_lock), D <= 1,
// with mu_p the volumetric strain the crushing leaves (AfcPressure::plastic_volumetric_strain).
#include <array>
#include <memory>
#include <string_view>

#include "shard/material/eos/afc_pressure.hpp"
#include "shard/material/strength/strength_model.hpp"

namespace shard::config::detail {
class TableReader;
}

namespace shard::material {

// Deck strength type "afc" (seed 002, eqs. 5, 6 and 9).
struct AfcStrengthParameters {
  double C1 = 0.0, C2 = 0.0;    // Pa
  double C3 = 0.0, C11 = 0.0;   // Huh-Kang rate coefficients
  double C4 = 0.0;              // pressure slope of the compression surface
  double An = 0.0;              // 1/Pa
  double p_lock = 0.0;          // Pa, the surface is flat beyond this pressure (Shard's reading)
  double extension_ratio = 1.0; // psi of Willam-Warnke, 0.5 <= psi <= 1
  double D1 = 0.0;              // 1/Pa, damage constant of eq. 9
  // The material's AFC equation of state (t_max, mu_lock, ...) and density, which the deck
  // loader copies here from [material.eos] and `density`.
  AfcEosParameters eos;
  double rho0 = 0.0; // kg/m^3
};

// Willam & Warnke (1975) elliptic Lode factor for the Lode angle theta in [0, pi/3] (0 on the
// extension meridian) and psi in [1/2, 1]:
//   R = [2 (1 - psi^2) cos t + (2 psi - 1) sqrt(4 (1 - psi^2) cos^2 t + 5 psi^2 - 4 psi)]
//       / [4 (1 - psi^2) cos^2 t + (2 psi - 1)^2].
double willam_warnke(double theta, double psi);

// cos 3 theta = (3 sqrt 3 / 2) J3 / J2^(3/2) of a deviator (-1, the compression meridian, for a
// zero deviator).
double lode_cos_3theta(const SymmetricTensor& S);

class AfcStrength final : public StrengthModel {
public:
  // The model's entry in the registry (strength_models.hpp) and its deck schema.
  using Parameters = AfcStrengthParameters;
  static constexpr std::string_view deck_type = "afc";
  static constexpr std::array<std::string_view, 11> deck_keys{
      "type",   "shear_modulus",   "C1", "C2", "C3", "C4", "C11", "An",
      "p_lock", "extension_ratio", "D1"};
  static Parameters read(const config::detail::TableReader& strength);
  static std::unique_ptr<StrengthModel> make(double shear_modulus, const Parameters& p) {
    return std::make_unique<AfcStrength>(shear_modulus, p);
  }

  AfcStrength(double shear_modulus, const AfcStrengthParameters& p);
  // The surface of eqs. 5-6 including its damage dependence.
  double flow_stress(const StrengthState& state) const override;
  double yield_stress(const StrengthState& state) const override { return flow_stress(state); }
  // In compression eq. 5 leaves C1 - C1 exp(An I1) - C4 I1 at D = 1.
  bool has_residual_strength() const override { return true; }
  bool invariant_dependent() const override { return true; }
  void commit_history(StrengthHistory history, const StrengthState& state, double rho,
                      double dep) const override;

private:
  AfcStrengthParameters p_;
  AfcPressure pressure_;
};

} // namespace shard::material
