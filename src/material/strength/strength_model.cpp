#include "shard/material/strength/strength_model.hpp"

#include <algorithm>
#include <limits>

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

} // namespace shard::material
