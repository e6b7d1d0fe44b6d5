#include "shard/config/config.hpp"

#include <algorithm>

namespace shard::config {

int dimension(Geometry g) {
  switch (g) {
  case Geometry::one_d:
    return 1;
  case Geometry::two_d:
  case Geometry::two_d_cylindrical:
    return 2;
  case Geometry::three_d:
    return 3;
  }
  return 3;
}

bool cylindrical(Geometry g) {
  return g == Geometry::two_d_cylindrical;
}

bool solid_mechanics(const Config& cfg) {
  // The axisymmetric equations are written in the stress-tensor form (hoop terms).
  if (cfg.sph.gradient_correction || cfg.contact.enabled || cylindrical(cfg.run.geometry))
    return true;
  for (const auto& b : cfg.boundaries)
    if (b.type == BoundaryType::wall && b.friction > 0.0)
      return true;
  for (const auto& m : cfg.materials)
    if (material::has_strength(m.strength) || m.artificial_stress.epsilon > 0.0 ||
        material::has_damage(m.damage))
      return true;
  return false;
}

bool damage_models(const Config& cfg) {
  for (const auto& m : cfg.materials)
    if (material::has_damage(m.damage))
      return true;
  return false;
}

bool reports_fragments(const Config& cfg) {
  return cfg.fragments.enabled || damage_models(cfg);
}

bool compaction(const Config& cfg) {
  for (const auto& m : cfg.materials)
    if (material::has_compaction(m.eos))
      return true;
  return false;
}

} // namespace shard::config
