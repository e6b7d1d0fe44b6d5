#pragma once
// The isentrope of an equation of state through its reference state (rho0, u = 0): the
// specific internal energy u_s(rho) that a reversible (adiabatic, shock-free) compression or
// expansion from rho0 stores. By the first law at ds = 0, du = -p d(1/rho), so
//
//   du_s / drho = p(rho, u_s) / rho^2,     u_s(rho0) = 0.
//
// u - u_s(rho) is the part of a particle's energy that entropy production put there (plastic
// work, shock and viscous dissipation): the energy a temperature is read from. The curve is
// integrated once (classical fourth-order Runge-Kutta on a uniform grid of rho / rho0 in
// [0.5, 3]) and evaluated by cubic Hermite interpolation with the exact slopes p / rho^2 of the
// nodes; beyond the grid it continues with the slope of its end.
#include <vector>

#include "shard/material/eos/equation_of_state.hpp"

namespace shard::material {

class ReferenceIsentrope {
public:
  // The pressure is that of eos.evaluate (after any tension cut-off: the work the particle
  // actually does). rho0 > 0.
  ReferenceIsentrope(const EquationOfState& eos, double rho0);
  // J/kg.
  double energy(double rho) const;

private:
  double step_; // grid spacing in rho
  double rho_first_;
  std::vector<double> u_, slope_; // u_s and du_s/drho at the nodes
};

} // namespace shard::material
