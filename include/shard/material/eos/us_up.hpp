#pragma once
// Mie-Grueneisen equation of state referenced to the linear Us-up Hugoniot Us = c0 + s up, with
// Gamma rho = Gamma0 rho0 (Meyers 1994, "Dynamic behavior of materials", ch. 5), eta = 1 -
// rho0/rho:
//   p = p_H(rho) + Gamma0 rho0 (e - e_H(rho)),
//   eta > 0:  p_H = rho0 c0^2 eta / (1 - s eta)^2,  e_H = p_H eta / (2 rho0),
//   eta <= 0: p_H = rho0 c0^2 eta,                  e_H = 0 (Shard's choice: a linear cold
//             curve in tension, continuous in value and slope at eta = 0).
// Valid for s eta < 1.
#include <limits>

#include "shard/material/eos/equation_of_state.hpp"

namespace shard::material {

class UsUp final : public AnalyticEquationOfState {
public:
  UsUp(double rho0, const config::UsUpParameters& params,
       double p_min = -std::numeric_limits<double>::infinity());
  PressureDerivatives pressure(double rho, double u) const override;

private:
  double rho0_;
  config::UsUpParameters m_;
};

} // namespace shard::material
