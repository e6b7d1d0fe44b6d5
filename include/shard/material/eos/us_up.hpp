#pragma once
// Mie-Grueneisen equation of state referenced to the linear Us-up Hugoniot Us = c0 + s up, with
// Gamma rho = Gamma0 rho0 (Meyers 1994, "Dynamic behavior of materials", ch. 5), eta = 1 -
// rho0/rho:
//   p = p_H(rho) + Gamma0 rho0 (e - e_H(rho)),
//   eta > 0:  p_H = rho0 c0^2 eta / (1 - s eta)^2,  e_H = p_H eta / (2 rho0),
//   eta <= 0: p_H = rho0 c0^2 eta,                  e_H = 0 (Shard's choice: a linear cold
//             curve in tension, continuous in value and slope at eta = 0).
// Valid for s eta < 1.
#include <array>
#include <limits>
#include <string_view>

#include "shard/material/eos/equation_of_state.hpp"

namespace shard::config::detail {
class TableReader;
}

namespace shard::material {

// Linear Us = c0 + s up (deck type "us-up").
struct UsUpParameters {
  double c0 = 0.0;     // m/s, > 0
  double s = 0.0;      // >= 0
  double gamma0 = 0.0; // >= 0
};

class UsUp final : public AnalyticEquationOfState {
public:
  // The model's entry in the registry (eos_models.hpp) and its deck schema.
  using Parameters = UsUpParameters;
  static constexpr std::string_view deck_type = "us-up";
  static constexpr std::array<std::string_view, 5> deck_keys{"type", "c0", "s", "gamma0", "p_min"};
  static Parameters read(const config::detail::TableReader& eos);

  UsUp(double rho0, const UsUpParameters& params,
       double p_min = -std::numeric_limits<double>::infinity());
  PressureDerivatives pressure(double rho, double u) const override;

private:
  double rho0_;
  UsUpParameters m_;
};

} // namespace shard::material
