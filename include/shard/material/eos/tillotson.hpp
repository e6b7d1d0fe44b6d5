#pragma once
// Tillotson (1962) equation of state for rock, as given by Melosh (1989, "Impact cratering",
// appendix II) and Benz & Asphaug (1999, Icarus 142, 5). With eta = rho/rho0,
// mu = eta - 1, omega = e/(e0 eta^2) + 1, z = 1/eta - 1:
//   compressed, or expanded and cold (eta >= 1 or e <= e_iv):
//     p_c = (a + b/omega) rho e + A mu + B mu^2,
//   expanded and hot (eta < 1, e >= e_cv):
//     p_e = a rho e + [b rho e/omega + A mu exp(-beta z)] exp(-alpha z^2),
//   hybrid (eta < 1, e_iv < e < e_cv): p = [(e - e_iv) p_e + (e_cv - e) p_c] / (e_cv - e_iv).
// Valid for omega > 0, i.e. e > -e0 eta^2.
#include <array>
#include <limits>
#include <string_view>

#include "shard/material/eos/equation_of_state.hpp"

namespace shard::config::detail {
class TableReader;
}

namespace shard::material {

// Tillotson's constants (deck type "tillotson").
struct TillotsonParameters {
  double A = 0.0;     // Pa, > 0
  double B = 0.0;     // Pa, >= 0
  double a = 0.0;     // >= 0
  double b = 0.0;     // >= 0
  double alpha = 0.0; // >= 0
  double beta = 0.0;  // >= 0
  double e0 = 0.0;    // J/kg, > 0
  double e_iv = 0.0;  // J/kg, energy of incipient vaporisation, > 0
  double e_cv = 0.0;  // J/kg, energy of complete vaporisation, > e_iv
};

class Tillotson final : public AnalyticEquationOfState {
public:
  // The model's entry in the registry (eos_models.hpp) and its deck schema.
  using Parameters = TillotsonParameters;
  static constexpr std::string_view deck_type = "tillotson";
  static constexpr std::array<std::string_view, 11> deck_keys{
      "type", "A", "B", "a", "b", "alpha", "beta", "e0", "e_iv", "e_cv", "p_min"};
  static Parameters read(const config::detail::TableReader& eos);

  Tillotson(double rho0, const TillotsonParameters& params,
            double p_min = -std::numeric_limits<double>::infinity());
  PressureDerivatives pressure(double rho, double u) const override;

  // The two branches on their own (for any state), which pressure() selects or blends.
  PressureDerivatives compressed(double rho, double u) const;
  PressureDerivatives expanded(double rho, double u) const;

private:
  double rho0_;
  TillotsonParameters m_;
};

} // namespace shard::material
