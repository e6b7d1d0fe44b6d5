#pragma once
// Monaghan-Gingold artificial viscosity (Monaghan & Gingold 1983, J. Comput. Phys. 52, 374;
// Monaghan 1992, ARA&A 30, 543, eq. 4.1):
//   mu_ij = h_ij v_ij.x_ij / (r_ij^2 + eps h_ij^2)
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij   if v_ij.x_ij < 0, else 0
// with pair means h_ij, c_ij, rho_ij. The Balsara (1995, J. Comput. Phys. 121, 357) switch
//   f_i = |div v| / (|div v| + |curl v| + 1e-4 c_i / h_i)
// scales Pi_ij by (f_i + f_j)/2 to quench it in shear flows.
#include <algorithm>
#include <cmath>

namespace shard::hydro {

struct PairViscosity {
  double pi; // Pi_ij, m^5 / (kg s^2), i.e. (m/s)^2 / (kg/m^3)
  double mu; // |mu_ij|, m/s, for the signal speed
};

inline PairViscosity monaghan_gingold(double vdotx, double r2, double h_ij, double c_ij,
                                      double rho_ij, double alpha, double beta, double eps) {
  if (vdotx >= 0.0)
    return {0.0, 0.0};
  const double mu = h_ij * vdotx / (r2 + eps * h_ij * h_ij);
  return {(-alpha * c_ij * mu + beta * mu * mu) / rho_ij, -mu};
}

inline double balsara_factor(double div_v, double curl_v, double cs, double h) {
  const double a = std::abs(div_v);
  return a / (a + std::abs(curl_v) + 1e-4 * cs / h + 1e-300);
}

} // namespace shard::hydro
