#include "shard/material/strength/strength_model.hpp"

#include <algorithm>
#include <limits>

#include "shard/material/strength/afc_strength.hpp"
#include "shard/material/strength/elastic_perfectly_plastic.hpp"
#include "shard/material/strength/johnson_cook_strength.hpp"

namespace shard::material {

double StrengthModel::temperature(double) const {
  return 0.0;
}

double StrengthModel::yield_stress(const StrengthState& state) const {
  const double intact = 1.0 - std::clamp(state.damage, 0.0, 1.0);
  if (intact == 0.0)
    return 0.0; // also for an elastic solid, whose flow stress is +inf
  const double y = flow_stress(state);
  return intact == 1.0 ? y : intact * y; // keeps +inf for an intact elastic solid
}

std::unique_ptr<StrengthModel> make_strength_model(const config::StrengthParameters& params) {
  switch (params.type) {
  case config::StrengthType::hydrodynamic:
    return nullptr;
  case config::StrengthType::elastic:
    return std::make_unique<ElasticPerfectlyPlastic>(params.shear_modulus,
                                                     std::numeric_limits<double>::infinity());
  case config::StrengthType::elastic_plastic:
    return std::make_unique<ElasticPerfectlyPlastic>(params.shear_modulus, params.yield_stress);
  case config::StrengthType::johnson_cook:
    return std::make_unique<JohnsonCookStrength>(params.shear_modulus, params.johnson_cook);
  case config::StrengthType::afc:
    return std::make_unique<AfcStrength>(params.shear_modulus, params.afc);
  }
  return nullptr;
}

} // namespace shard::material
