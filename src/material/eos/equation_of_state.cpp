#include "shard/material/eos/equation_of_state.hpp"

#include <stdexcept>

#include "shard/material/eos/ideal_gas.hpp"

namespace shard::material {

// The registry of equations of state: one line per model.
std::unique_ptr<EquationOfState> make_equation_of_state(const config::EosParameters& params) {
  switch (params.type) {
  case config::EosType::ideal_gas:
    return std::make_unique<IdealGas>(params.gamma);
  }
  throw std::invalid_argument("unknown equation of state");
}

} // namespace shard::material
