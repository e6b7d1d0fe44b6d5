#include "shard/material/damage/grady_kipp_damage.hpp"

#include <algorithm>
#include <cmath>

#include "shard/config/deck_reader.hpp"

namespace shard::material {

double GradyKippDamage::advance(core::ParticleStore& s, std::size_t i,
                                const DamageStep& step) const {
  double& D = s.damage[i];
  const auto kept =
      static_cast<std::ptrdiff_t>(std::min(s.flaw_count[i], static_cast<double>(p_.max_flaws)));
  // The intact material's strain (section 13.2): its stress over its Young's modulus.
  const double sigma_1 =
      largest_principal_value(intact_stress(s, i, settings_.scale_shear_modulus));
  const double E = young_modulus(s, i, step.shear_modulus);
  const double eps = (sigma_1 > 0.0 && E > 0.0 && D < 1.0) ? sigma_1 / E : 0.0;
  const double* flaws = &s.flaw_strain[i * static_cast<std::size_t>(s.max_flaws())];
  const auto active = std::upper_bound(flaws, flaws + kept, eps) - flaws;
  s.active_flaws[i] = static_cast<double>(active);
  if (active == 0 || D >= 1.0)
    return std::numeric_limits<double>::infinity();
  const int d = settings_.crack_dimension;
  const double rate = std::pow(static_cast<double>(active), 1.0 / d) * settings_.crack_speed *
                      s.cs[i] / step.support_radius;
  const double cap =
      p_.flaw_limiter ? static_cast<double>(active) / static_cast<double>(kept) : 1.0;
  return grow_damage(D, rate, cap, d, step);
}

GradyKippDamage::Parameters GradyKippDamage::read(const config::detail::TableReader& t,
                                                  const StrengthParameters&) {
  using config::detail::greater_than;
  using config::detail::interval;
  constexpr auto closed_end = config::detail::Range::End::closed;
  Parameters g;
  g.seeding = t.choice<FlawSeeding>("seeding", {{"sphsf", FlawSeeding::sphsf},
                                                {"benz-asphaug", FlawSeeding::benz_asphaug}})
                  .value_or(g.seeding);
  g.weibull_k = t.required_number("weibull_k", greater_than(0.0));
  g.weibull_m = t.required_number("weibull_m", greater_than(0.0));
  if (g.seeding == FlawSeeding::sphsf) {
    g.flaw_density = t.required_number("flaw_density", greater_than(0.0));
  } else if (t.has("flaw_density")) {
    t.fail(*t.find("flaw_density"), t.key_in("flaw_density") +
                                        " is for seeding = \"sphsf\"; Benz-Asphaug seeding "
                                        "sets the number of flaws itself");
  }
  if (const auto n = t.integer("max_flaws", interval(1.0, closed_end, 100000.0, closed_end)))
    g.max_flaws = static_cast<int>(*n);
  // The limiter is Benz & Asphaug's, for their seeding, where a particle's kept flaws are all
  // its flaws; SPHSF keeps only the weakest max_flaws of about flaw_density V (theory manual,
  // section 13.2).
  g.flaw_limiter = t.boolean("flaw_limiter").value_or(g.seeding == FlawSeeding::benz_asphaug);
  return g;
}

} // namespace shard::material
