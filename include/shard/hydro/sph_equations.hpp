#pragma once
// The SPH sums of the hydro core, one neighbour loop each, over raw arrays of the particle store.
// Templated on the dimension D and the kernel shape so that the kernel inlines.
#include <cstddef>

#include "shard/config/config.hpp"
#include "shard/core/particle_store.hpp"
#include "shard/neighbour/cell_list.hpp"

namespace shard::hydro {

// Density by summation (gather, rho_i = sum_j m_j W(r_ij, h_i), self term included) when
// `summation` is set, and in any case the velocity divergence and curl magnitude used by the
// Balsara switch:  div v_i = -(1/rho_i) sum_j m_j v_ij . grad_i W_ij,
//                  curl v_i = (1/rho_i) |sum_j m_j v_ij x grad_i W_ij|.
template <int D, class Shape>
void density_sums(core::ParticleStore& s, const neighbour::CellList& nl, bool summation);

struct ForceParameters {
  config::ArtificialViscosity viscosity;
  bool continuity = false; // also compute drho/dt
  double xsph = 0.0;       // XSPH epsilon (Monaghan 1989), 0 disables
  double cfl = 0.3;
};

// Momentum and energy in the compatible symmetric form (Monaghan 1992, eqs. 3.1 and 3.5), with
// the gradient of the symmetrised kernel gW_ij = (grad W(r_ij, h_i) + grad W(r_ij, h_j))/2:
//   dv_i/dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) gW_ij
//   du_i/dt =  sum_j m_j (p_i/rho_i^2 + Pi_ij/2) v_ij . gW_ij
//   drho_i/dt = sum_j m_j v_ij . gW_ij                              (continuity option)
//   xsph_i = eps sum_j (m_j / rho_ij) (v_j - v_i) W_ij             (XSPH option)
// so that pair forces are equal and opposite and the total energy is conserved by the sums.
// Returns the smallest Courant time step of the particles [first, last):
//   dt_i = cfl h_i / (c_i + 1.2 (alpha c_i + beta max_j mu_ij))     (Monaghan 1992, eq. 10.2)
template <int D, class Shape>
double momentum_energy(core::ParticleStore& s, const neighbour::CellList& nl,
                       const ForceParameters& params);

} // namespace shard::hydro
