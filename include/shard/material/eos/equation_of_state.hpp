#pragma once
// An equation of state: pressure and sound speed of one particle from its density and specific
// internal energy. Point-wise, no particle loops; models are chosen by the deck's `type` string.
#include <memory>

#include "shard/config/config.hpp"

namespace shard::material {

struct EosState {
  double p;  // Pa
  double cs; // m/s, adiabatic sound speed
};

class EquationOfState {
public:
  virtual ~EquationOfState() = default;
  virtual EosState evaluate(double rho, double u) const = 0;
};

std::unique_ptr<EquationOfState> make_equation_of_state(const config::EosParameters& params);

} // namespace shard::material
