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
#include <limits>

#include "shard/material/eos/equation_of_state.hpp"

namespace shard::material {

class Tillotson final : public AnalyticEquationOfState {
public:
  Tillotson(double rho0, const config::TillotsonParameters& params,
            double p_min = -std::numeric_limits<double>::infinity());
  PressureDerivatives pressure(double rho, double u) const override;

  // The two branches on their own (for any state), which pressure() selects or blends.
  PressureDerivatives compressed(double rho, double u) const;
  PressureDerivatives expanded(double rho, double u) const;

private:
  double rho0_;
  config::TillotsonParameters m_;
};

} // namespace shard::material
