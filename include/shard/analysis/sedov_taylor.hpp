#pragma once
// Sedov-Taylor point blast in an ideal gas of uniform density rho0 and zero pressure, in planar
// (dim = 1), cylindrical (dim = 2) and spherical (dim = 3) symmetry.
//
// The similarity profile is Sedov's closed-form parametric solution (Sedov 1959) in the notation
// of Kamm 2000 (LA-UR-00-6055) and Kamm & Timmes 2007 (LA-UR-07-2849), standard case with
// density exponent omega = 0. Its exponents have a removable singularity at omega = j (2 - gamma),
// i.e. gamma = 2 here, where its analytic limit (Book 1994) is used. The energy constant alpha is
// computed from the profile by numerical quadrature of the energy integral, never tabulated.
//
// Energy convention: E is the total blast energy of the symmetric solution,
//   dim = 3: the energy of the point source (J);
//   dim = 2: the energy per unit length of the line source (J/m);
//   dim = 1: the energy per unit area of the plane source, counting both half-spaces x < 0 and
//            x > 0 (J/m^2). Kamm & Timmes count one half-space: their alpha is half of ours.
// With it, E = alpha rho0 R^(d+2) / t^2, and the shock radius is
//   R(t) = xi0 (E t^2 / rho0)^(1/(d+2)),  xi0 = alpha^(-1/(d+2)).
//
// Radii are distances from the centre, axis or plane (r = |x| in planar symmetry), velocities are
// radial (positive outward; in planar symmetry the gas at x < 0 moves with -v).

namespace shard::analysis {

class SedovTaylor {
public:
  struct Point {
    double rho = 0.0; // kg/m^3
    double v = 0.0;   // m/s, radial
    double p = 0.0;   // Pa
  };

  // Throws std::invalid_argument unless dim is 1, 2 or 3 and gamma > 1, and gamma < 7 for
  // dim = 3 (at gamma = 7 the spherical blast turns into Kamm & Timmes' singular case, beyond it
  // into their vacuum case, neither of which is implemented).
  SedovTaylor(double gamma, int dim);

  double gamma() const { return gamma_; }
  int dim() const { return dim_; }

  // E = alpha rho0 R^(d+2) / t^2, and R = xi0 (E t^2 / rho0)^(1/(d+2)).
  double alpha() const { return alpha_; }
  double xi0() const { return xi0_; }

  // Shock radius R(t) and speed dR/dt = 2 R / ((d + 2) t); E, rho0 and t must be positive.
  double shock_radius(double E, double rho0, double t) const;
  double shock_speed(double E, double rho0, double t) const;

  // Density, velocity and pressure at distance r >= 0 at time t > 0. Ahead of the shock
  // (r > R) the gas is at rest with density rho0 and zero pressure; at r = R the post-shock
  // (Rankine-Hugoniot) state.
  Point profile(double r, double E, double rho0, double t) const;

private:
  // Logarithms of the dimensionless parametric functions at V = V0 + delta, given
  // log_delta = ln(delta) (delta may underflow to zero at the centre).
  struct Similarity {
    double log_lambda;  // ln(r / R)
    double log_f;       // ln(v / v2)
    double log_g;       // ln(rho / rho2)
    double log_h;       // ln(p / p2)
    double dlog_lambda; // d ln(lambda) / d ln(delta)
  };
  Similarity similarity(double log_delta) const;
  double solve_log_delta(double log_lambda) const;
  double energy_integral() const;

  double gamma_;
  int dim_;
  bool singular_; // gamma = 2: the limit of the exponents alpha_4, alpha_5 is used
  // Kamm 2000, eqs. 33-37 (a..e) and 42-47 (alpha_0..alpha_5), omega = 0.
  double a_, b_, c_, d_, e_;
  double a0_, a1_, a2_, a3_, a4_, a5_;
  double v0_, v2_;
  double alpha_;
  double xi0_;
};

} // namespace shard::analysis
