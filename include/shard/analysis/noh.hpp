#pragma once
// Noh implosion (Noh 1987, J. Comput. Phys. 72, 78): cold ideal gas of uniform density rho0
// streaming with speed v0 towards the plane (dim = 1), axis (dim = 2) or centre (dim = 3). A
// shock reflects from the origin and moves out at D = (gamma - 1) v0 / 2 into gas compressed by
// convergence; behind it the gas is at rest.
//
// Radii are distances from the plane, axis or centre (r = |x| in planar symmetry), velocities are
// radial (positive outward; the inflow has v = -v0).

namespace shard::analysis {

class NohSolution {
public:
  struct Point {
    double rho = 0.0; // kg/m^3
    double v = 0.0;   // m/s, radial
    double p = 0.0;   // Pa
    double e = 0.0;   // specific internal energy, J/kg
  };

  // Throws std::invalid_argument unless gamma > 1, dim is 1, 2 or 3, rho0 > 0 and v0 > 0.
  NohSolution(double gamma, int dim, double rho0, double v0);

  double gamma() const { return gamma_; }
  int dim() const { return dim_; }
  double rho0() const { return rho0_; }
  double v0() const { return v0_; }

  double shock_speed() const { return 0.5 * (gamma_ - 1.0) * v0_; }
  double shock_radius(double t) const;

  // The uniform state behind the shock.
  double post_shock_density() const;
  double post_shock_pressure() const;
  double post_shock_energy() const { return 0.5 * v0_ * v0_; }

  // State at distance r >= 0 and time t >= 0. For r < R(t) the shocked state; for r >= R(t) the
  // converging inflow (at t = 0 everywhere the initial state).
  Point at(double r, double t) const;

private:
  double gamma_;
  int dim_;
  double rho0_;
  double v0_;
};

} // namespace shard::analysis
