#include "shard/material/eos/ideal_gas.hpp"

#include <cmath>
#include <stdexcept>

#include "shard/config/deck_reader.hpp"

namespace shard::material {

IdealGas::IdealGas(const IdealGasParameters& p) : gamma_(p.gamma) {
  if (!(gamma_ > 1.0))
    throw std::invalid_argument("ideal gas: gamma must exceed 1");
}

EosState IdealGas::evaluate(double rho, double u) const {
  const double p = (gamma_ - 1.0) * rho * u;
  // A vanishing internal energy gives a vanishing sound speed; keep it non-negative.
  const double cs = std::sqrt(std::max(0.0, gamma_ * (gamma_ - 1.0) * u));
  return {p, cs};
}

IdealGas::Parameters IdealGas::read(const config::detail::TableReader& eos) {
  Parameters p;
  p.gamma = eos.number_or("gamma", p.gamma, config::detail::greater_than(1.0));
  return p;
}

} // namespace shard::material
