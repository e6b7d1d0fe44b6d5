#pragma once
// Grady-Kipp damage growth in the form of Benz & Asphaug (1994, Icarus 107, 98; 1995, Comput.
// Phys. Commun. 87, 253), on the flaws of flaw_seeding.hpp (theory manual, section 13.2).
//
// The local strain is eps = sigma_1 / E, sigma_1 the largest principal value of the stress the
// intact part of the particle carries (intact_stress: the coupling's (1 - D) undone where it
// acts, on the tension p < 0 and, with a scaled shear modulus, on S; tension positive) and E
// the intact Young's modulus. Benz & Asphaug write it sigma / ((1 - D) E), for a model whose
// damage scales every component of the stress; here it scales only those, so dividing the
// whole stress by (1 - D) would amplify an elastic S, and activation would feed itself. The flaws
// of the particle whose activation strain eps exceeds are active, n_a of them; the cracks they
// start grow at c_g = crack_speed c_L across the kernel support R_s = kappa h, so that
//   d(D^(1/d))/dt = n_a^(1/d) c_g / R_s,
// d = crack_dimension (3; 2 in planar 2D). With the flaw limiter, D <= n_a / n_t, n_t the flaws
// the particle keeps (Benz & Asphaug 1994, section 3). Growth stops while no flaw is active
// (compression, or tension below the weakest flaw).
#include <array>
#include <memory>
#include <string_view>

#include "shard/material/damage/damage_model.hpp"
#include "shard/material/strength/strength_models.hpp"

namespace shard::material {

enum class FlawSeeding { sphsf, benz_asphaug };

// n(eps) = k eps^m flaws per unit volume activate at a tensile strain <= eps (deck damage type
// "grady-kipp").
struct GradyKippParameters {
  FlawSeeding seeding = FlawSeeding::sphsf;
  double weibull_k = 0.0;    // 1/m^3, > 0
  double weibull_m = 0.0;    // Weibull modulus, > 0
  double flaw_density = 0.0; // 1/m^3, mean flaws per unit volume (SPHSF), > 0
  int max_flaws = 10;        // the weakest kept per particle, >= 1
  bool flaw_limiter = true;  // D <= n_active / n_kept (Benz & Asphaug 1994); the deck's
                             // default: only with Benz-Asphaug seeding
};

class GradyKippDamage final : public DamageModel {
public:
  // The model's entry in the registry (damage_models.hpp) and its deck schema.
  using Parameters = GradyKippParameters;
  static constexpr std::string_view deck_type = "grady-kipp";
  static constexpr std::array<std::string_view, 11> deck_keys{
      "type",      "shear_modulus", "separation",   "crack_speed", "crack_dimension", "seeding",
      "weibull_k", "weibull_m",     "flaw_density", "max_flaws",   "flaw_limiter"};
  static constexpr bool crack_growth = true;
  static constexpr bool couples_at_failure = false;
  static Parameters read(const config::detail::TableReader& t, const StrengthParameters& strength);
  static std::unique_ptr<DamageModel> make(const DamageSettings& settings, const Parameters& p,
                                           const StrengthParameters&) {
    return std::make_unique<GradyKippDamage>(settings, p);
  }
  // Its per-particle state: the kept flaws' activation strains.
  static void add_fields(core::ParticleStore& s, const Parameters& p) {
    s.enable_flaws(p.max_flaws);
  }

  GradyKippDamage(const DamageSettings& settings, const GradyKippParameters& p)
      : settings_(settings), p_(p) {}
  double advance(core::ParticleStore& s, std::size_t i, const DamageStep& step) const override;

private:
  DamageSettings settings_;
  GradyKippParameters p_;
};

} // namespace shard::material
