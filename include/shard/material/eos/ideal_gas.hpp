#pragma once
// Ideal gas: p = (gamma - 1) rho u, c = sqrt(gamma p / rho).
#include "shard/material/eos/equation_of_state.hpp"

namespace shard::material {

class IdealGas final : public EquationOfState {
public:
  explicit IdealGas(double gamma);
  EosState evaluate(double rho, double u) const override;
  double gamma() const { return gamma_; }

private:
  double gamma_;
};

} // namespace shard::material
