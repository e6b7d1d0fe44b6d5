#include "shard/material/eos/equation_of_state.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shard::material {

AnalyticEquationOfState::AnalyticEquationOfState(double p_min, double cs_floor)
    : p_min_(p_min), cs_floor_(cs_floor) {
  if (std::isnan(p_min) || p_min > 0.0)
    throw std::invalid_argument("equation of state: p_min must be <= 0");
}

EosState AnalyticEquationOfState::evaluate(double rho, double u) const {
  const auto d = pressure(rho, u);
  const double c2 = d.dp_drho + d.p / (rho * rho) * d.dp_du;
  return {std::max(d.p, p_min_), std::sqrt(std::max(c2, cs_floor_ * cs_floor_))};
}

} // namespace shard::material
