#pragma once
// Mie-Grueneisen equation of state in Steinberg's form (Steinberg 1996, LLNL report
// UCRL-MA-106439), with mu = rho/rho0 - 1 and Gamma(mu) = Gamma0 + a mu:
//   mu > 0:  p = rho0 c0^2 mu [1 + (1 - Gamma0/2) mu - a/2 mu^2] / D^2 + Gamma(mu) rho0 e,
//            D = 1 - (s1 - 1) mu - s2 mu^2/(mu + 1) - s3 mu^3/(mu + 1)^2,
//   mu <= 0: p = rho0 c0^2 mu + Gamma(mu) rho0 e.
// On the Hugoniot of Us = c0 + s1 up + s2 up^2/Us + s3 up^3/Us^2 it gives p = rho0 Us up at
// e = up^2/2 exactly. Valid for D > 0 (compressions below the pole of D).
#include <array>
#include <limits>
#include <string_view>

#include "shard/material/eos/equation_of_state.hpp"

namespace shard::config::detail {
class TableReader;
}

namespace shard::material {

// Steinberg's constants (deck type "mie-gruneisen").
struct MieGruneisenParameters {
  double c0 = 0.0;     // m/s, bulk sound speed, > 0
  double s1 = 0.0;     // Us-up slope coefficients, s1 >= 0
  double s2 = 0.0;     //
  double s3 = 0.0;     //
  double gamma0 = 0.0; // Grueneisen coefficient at rho0, >= 0
  double a = 0.0;      // first-order volume correction to gamma0, >= 0
};

class MieGruneisen final : public AnalyticEquationOfState {
public:
  // The model's entry in the registry (eos_models.hpp) and its deck schema.
  using Parameters = MieGruneisenParameters;
  static constexpr std::string_view deck_type = "mie-gruneisen";
  static constexpr std::array<std::string_view, 8> deck_keys{"type", "c0",     "s1", "s2",
                                                             "s3",   "gamma0", "a",  "p_min"};
  static Parameters read(const config::detail::TableReader& eos);

  MieGruneisen(double rho0, const MieGruneisenParameters& params,
               double p_min = -std::numeric_limits<double>::infinity());
  PressureDerivatives pressure(double rho, double u) const override;

private:
  double rho0_;
  MieGruneisenParameters m_;
};

} // namespace shard::material
