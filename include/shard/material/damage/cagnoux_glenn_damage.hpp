#pragma once
// Cagnoux-Glenn damage as Shard interprets it (theory manual, section 13.3). The SPHINX model
// of that name (seed 000: a threshold stress with a +-10% random variation per particle, then
// time-dependent growth) is defined in reports that are not public; Shard builds it from the
// known pieces, and every part below that is not from a cited source is an assumption:
//   - onset (Shard): when the largest principal stress of the intact material sigma_1
//     (intact_stress, damage_model.hpp) first reaches the particle's threshold
//     sigma_c,i = sigma_c (1 + x (2 U_i - 1)), U_i uniform from (seed, id) (flaw_seeding.hpp);
//   - fragment size (Glenn & Chudnovsky 1986, J. Appl. Phys. 59, 1379): at onset, from the
//     energy balance of a fragment of size s at the tensile strain rate e,
//       s = (4/e) sqrt(alpha/3) sinh(phi/3),  phi = asinh(beta (3/alpha)^(3/2)),
//       alpha = 3 sigma_c^2 / (rho E),         beta = 3 K_IC^2 e / (2 rho^2 c^2),  c^2 = E/rho,
//     which tends to Grady's (24 K_IC^2 / (rho c e)^2)^(1/3) at high rates and to
//     2 K_IC^2 / sigma_c^2 at low rates;
//   - crack speed (Freund 1990, Dynamic Fracture Mechanics: the crack-tip equation of motion
//     K_IC = k(v) K_I, k(v) ~ 1 - v/c_R, c_g in place of c_R): with K_I proportional to sigma_1 and
//     equal to K_IC at the threshold, v = c_g (1 - sigma_c,i / sigma_1), c_g = crack_speed c_L
//     the terminal speed, zero at the threshold;
//   - growth (Shard): D is the fraction of the particle's volume its cracks have relieved. They
//     grow from their nuclei in both directions and relieve the volume they are the cracks of
//     once they have crossed half of it: half the fragment size s, or half the particle's
//     spacing Delta where that is smaller (the particle holds one crack),
//       d(D^(1/d))/dt = v / l,   l = min(s, Delta) / 2,
//     while sigma_1 > sigma_c,i (the relief of a neighbouring crack stops a particle's growth).
#include <array>
#include <memory>
#include <string_view>

#include "shard/material/damage/damage_model.hpp"
#include "shard/material/strength/strength_models.hpp"

namespace shard::material {

// Onset at a scattered tensile threshold, then growth at the crack speed over the
// Glenn-Chudnovsky fragment size (deck damage type "cagnoux-glenn").
struct CagnouxGlennParameters {
  double threshold_stress = 0.0;    // Pa, mean onset stress, > 0
  double threshold_variation = 0.1; // +- fraction of uniform scatter, 0 <= x < 1
  double fracture_toughness = 0.0;  // Pa m^(1/2), K_IC, > 0
};

// s of Glenn & Chudnovsky (m) for the onset stress sigma_c (Pa), K_IC (Pa m^(1/2)), rho, E and
// the tensile strain rate (1/s, the low-rate limit for rate <= 0).
double glenn_chudnovsky_size(double sigma_c, double toughness, double rho, double E,
                             double strain_rate);

// Freund's crack speed v = terminal_speed (1 - threshold / sigma_1) (m/s), 0 at or below the
// threshold (stresses in Pa, tension positive).
double freund_crack_speed(double terminal_speed, double threshold, double sigma_1);
// The length a particle's cracks cross to relieve it, min(s, Delta) / 2 (m), from the fragment
// size s and the particle spacing Delta (m; s alone for Delta <= 0).
double crack_growth_length(double fragment_size, double particle_size);

class CagnouxGlennDamage final : public DamageModel {
public:
  // The model's entry in the registry (damage_models.hpp) and its deck schema.
  using Parameters = CagnouxGlennParameters;
  static constexpr std::string_view deck_type = "cagnoux-glenn";
  static constexpr std::array<std::string_view, 8> deck_keys{"type",
                                                             "shear_modulus",
                                                             "separation",
                                                             "crack_speed",
                                                             "crack_dimension",
                                                             "threshold_stress",
                                                             "threshold_variation",
                                                             "fracture_toughness"};
  static constexpr bool crack_growth = true;
  static constexpr bool couples_at_failure = false;
  static Parameters read(const config::detail::TableReader& t, const StrengthParameters& strength);
  static std::unique_ptr<DamageModel> make(const DamageSettings& settings, const Parameters& p,
                                           const StrengthParameters&) {
    return std::make_unique<CagnouxGlennDamage>(settings, p);
  }
  // Its per-particle state: the onset threshold and the fragment size.
  static void add_fields(core::ParticleStore& s, const Parameters&) { s.enable_fracture_onset(); }

  CagnouxGlennDamage(const DamageSettings& settings, const CagnouxGlennParameters& p)
      : settings_(settings), p_(p) {}
  double advance(core::ParticleStore& s, std::size_t i, const DamageStep& step) const override;

private:
  DamageSettings settings_;
  CagnouxGlennParameters p_;
};

} // namespace shard::material
