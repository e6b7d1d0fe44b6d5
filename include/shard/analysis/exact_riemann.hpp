#pragma once
// Exact solution of the Riemann problem for the one-dimensional Euler equations of an ideal gas
// (Toro 2009, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., ch. 4).
//
// Two constant states meet at x = 0 at t = 0. The solution is self-similar in x/t: a left wave
// (shock or rarefaction fan), a contact discontinuity moving with u*, and a right wave. The star
// pressure p* is the root of the pressure function (Toro eq. 4.5), found by a safeguarded Newton
// iteration; the full wave pattern is then sampled at any x/t (Toro sec. 4.5).

namespace shard::analysis {

// Primitive state of the gas: density (kg/m^3), velocity (m/s), pressure (Pa).
struct GasState {
  double rho = 0.0;
  double u = 0.0;
  double p = 0.0;
};

class ExactRiemann {
public:
  enum class Wave { shock, rarefaction };

  // Throws std::invalid_argument unless gamma > 1 and both states have finite u and finite,
  // positive rho and p, and when the data generate a vacuum: u_R - u_L >= 2 (a_L + a_R) /
  // (gamma - 1) (pressure positivity condition, Toro eq. 4.40).
  ExactRiemann(GasState left, GasState right, double gamma);

  double gamma() const { return gamma_; }
  const GasState& left() const { return left_; }
  const GasState& right() const { return right_; }

  double p_star() const { return p_star_; }
  double u_star() const { return u_star_; } // also the contact speed
  double rho_star_left() const { return rho_star_left_; }
  double rho_star_right() const { return rho_star_right_; }

  Wave left_wave() const { return p_star_ > left_.p ? Wave::shock : Wave::rarefaction; }
  Wave right_wave() const { return p_star_ > right_.p ? Wave::shock : Wave::rarefaction; }

  // Signal speeds bounding the two non-linear waves. For a shock, head and tail speeds are both
  // the shock speed; for a rarefaction, the head is the edge facing the undisturbed state.
  double left_head_speed() const { return left_head_; }
  double left_tail_speed() const { return left_tail_; }
  double right_head_speed() const { return right_head_; }
  double right_tail_speed() const { return right_tail_; }

  // The state at similarity coordinate x/t. A point exactly on a discontinuity takes the state
  // on its left.
  GasState sample(double x_over_t) const;

private:
  double pressure_function(double p, const GasState& s, double a, double* derivative) const;
  void solve_star_pressure();

  GasState left_;
  GasState right_;
  double gamma_;
  double a_left_;
  double a_right_;
  double p_star_ = 0.0;
  double u_star_ = 0.0;
  double rho_star_left_ = 0.0;
  double rho_star_right_ = 0.0;
  double left_head_ = 0.0;
  double left_tail_ = 0.0;
  double right_head_ = 0.0;
  double right_tail_ = 0.0;
};

} // namespace shard::analysis
