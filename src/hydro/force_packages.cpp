#include "shard/hydro/force_packages.hpp"

#include <cmath>

#include "shard/material/damage/damage_response.hpp"
#include "shard/material/solid_response.hpp"

namespace shard::hydro {

ForcePackages::ForcePackages(const config::Config& cfg,
                             const std::vector<config::Boundary>& boundaries,
                             const material::SolidResponse& solid,
                             const material::DamageResponse& damage)
    : pressure_viscosity(cfg.sph.viscosity, cfg.time.cfl, cfg.sph.h_over_dx),
      artificial_stress(solid.artificial_stress(), solid.artificial_stress_exponents(),
                        cfg.sph.h_over_dx),
      contact(cfg.contact, cfg.sph.h_over_dx, cfg.time.cfl),
      sum_exclusion(damage.uses_sum_exclusion() ? damage.sum_exclusion() : std::vector<char>{}),
      wall_friction(boundaries, config::dimension(cfg.run.geometry)),
      axisymmetric(config::cylindrical(cfg.run.geometry),
                   cfg.sph.density == config::DensityMethod::continuity, cfg.time.cfl),
      continuity(cfg.sph.density == config::DensityMethod::continuity), xsph(cfg.sph.xsph),
      inert(cfg.sph.active_box.has_value() || std::isfinite(cfg.sph.max_velocity)) {}

core::FieldSet ForcePackages::density_fields() const {
  return core::FieldSet{core::Field::position, core::Field::velocity, core::Field::smoothing_length,
                        core::Field::active} |
         contact.density_fields(continuity);
}

core::FieldSet ForcePackages::force_fields(bool solid) const {
  core::FieldSet f = pressure_viscosity.fields();
  if (solid)
    f |= stress.fields() | artificial_stress.fields() | contact.fields() | sum_exclusion.fields() |
         wall_friction.fields() | axisymmetric.fields();
  return f;
}

core::FieldSet ForcePackages::written_fields(bool solid) const {
  core::FieldSet f = pressure_viscosity.writes();
  if (solid)
    f |= stress.writes() | artificial_stress.writes() | contact.writes() | sum_exclusion.writes() |
         wall_friction.writes() | axisymmetric.writes();
  // The loop's own sums: the XSPH velocity (zero without XSPH), the continuity rate, and the
  // interface force when it is recorded.
  f.insert(core::Field::xsph_velocity);
  if (continuity)
    f.insert(core::Field::density_rate);
  if (interface_force != nullptr)
    f.insert(core::Field::interface_force);
  return f;
}

} // namespace shard::hydro
