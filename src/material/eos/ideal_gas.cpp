#include "shard/material/eos/ideal_gas.hpp"

#include <cmath>
#include <stdexcept>

namespace shard::material {

IdealGas::IdealGas(double gamma) : gamma_(gamma) {
  if (!(gamma > 1.0))
    throw std::invalid_argument("ideal gas: gamma must exceed 1");
}

EosState IdealGas::evaluate(double rho, double u) const {
  const double p = (gamma_ - 1.0) * rho * u;
  // A vanishing internal energy gives a vanishing sound speed; keep it non-negative.
  const double cs = std::sqrt(std::max(0.0, gamma_ * (gamma_ - 1.0) * u));
  return {p, cs};
}

} // namespace shard::material
