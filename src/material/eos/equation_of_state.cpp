#include "shard/material/eos/equation_of_state.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shard/material/eos/afc_pressure.hpp"
#include "shard/material/eos/ideal_gas.hpp"
#include "shard/material/eos/mie_gruneisen.hpp"
#include "shard/material/eos/tillotson.hpp"
#include "shard/material/eos/us_up.hpp"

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

// The registry of equations of state: one line per model.
std::unique_ptr<EquationOfState> make_equation_of_state(const config::EosParameters& params) {
  switch (params.type) {
  case config::EosType::ideal_gas:
    return std::make_unique<IdealGas>(params.gamma);
  case config::EosType::mie_gruneisen:
    return std::make_unique<MieGruneisen>(params.rho0, params.mie_gruneisen, params.p_min);
  case config::EosType::us_up:
    return std::make_unique<UsUp>(params.rho0, params.us_up, params.p_min);
  case config::EosType::tillotson:
    return std::make_unique<Tillotson>(params.rho0, params.tillotson, params.p_min);
  case config::EosType::afc:
    return std::make_unique<AfcPressure>(params.rho0, params.afc);
  }
  throw std::invalid_argument("unknown equation of state");
}

} // namespace shard::material
