#include "shard/analysis/exact_riemann.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shard::analysis {

namespace {

void check_state(const GasState& s, const char* side) {
  if (!(std::isfinite(s.rho) && s.rho > 0.0) || !(std::isfinite(s.p) && s.p > 0.0) ||
      !std::isfinite(s.u)) {
    throw std::invalid_argument(std::string("ExactRiemann: the ") + side +
                                " state needs finite u and finite, positive rho and p");
  }
}

} // namespace

ExactRiemann::ExactRiemann(GasState left, GasState right, double gamma)
    : left_(left), right_(right), gamma_(gamma) {
  if (!(std::isfinite(gamma) && gamma > 1.0)) {
    throw std::invalid_argument("ExactRiemann: gamma must be finite and > 1");
  }
  check_state(left_, "left");
  check_state(right_, "right");
  a_left_ = std::sqrt(gamma_ * left_.p / left_.rho);
  a_right_ = std::sqrt(gamma_ * right_.p / right_.rho);

  // Pressure positivity condition (Toro 2009, eq. 4.40): otherwise the two rarefactions leave
  // a vacuum between them.
  if (2.0 * (a_left_ + a_right_) / (gamma_ - 1.0) <= right_.u - left_.u) {
    throw std::invalid_argument("ExactRiemann: the initial data generate a vacuum");
  }

  solve_star_pressure();

  double d_left = 0.0;
  double d_right = 0.0;
  const double f_left = pressure_function(p_star_, left_, a_left_, &d_left);
  const double f_right = pressure_function(p_star_, right_, a_right_, &d_right);
  u_star_ = 0.5 * (left_.u + right_.u) + 0.5 * (f_right - f_left); // Toro eq. 4.9

  const double g = gamma_;
  const double gm = (g - 1.0) / (g + 1.0);
  const double z = (g - 1.0) / (2.0 * g);

  if (left_wave() == Wave::shock) {
    const double ratio = p_star_ / left_.p;
    rho_star_left_ = left_.rho * (ratio + gm) / (gm * ratio + 1.0);                // Toro eq. 4.50
    left_head_ = left_.u - a_left_ * std::sqrt((g + 1.0) / (2.0 * g) * ratio + z); // eq. 4.52
    left_tail_ = left_head_;
  } else {
    const double ratio = p_star_ / left_.p;
    rho_star_left_ = left_.rho * std::pow(ratio, 1.0 / g); // Toro eq. 4.53
    left_head_ = left_.u - a_left_;                        // Toro eq. 4.55
    left_tail_ = u_star_ - a_left_ * std::pow(ratio, z);   // Toro eqs. 4.54-4.55
  }

  if (right_wave() == Wave::shock) {
    const double ratio = p_star_ / right_.p;
    rho_star_right_ = right_.rho * (ratio + gm) / (gm * ratio + 1.0); // Toro eq. 4.57
    right_head_ = right_.u + a_right_ * std::sqrt((g + 1.0) / (2.0 * g) * ratio + z); // eq. 4.59
    right_tail_ = right_head_;
  } else {
    const double ratio = p_star_ / right_.p;
    rho_star_right_ = right_.rho * std::pow(ratio, 1.0 / g); // Toro eq. 4.60
    right_head_ = right_.u + a_right_;                       // Toro eq. 4.62
    right_tail_ = u_star_ + a_right_ * std::pow(ratio, z);   // Toro eqs. 4.61-4.62
  }
}

// f_K(p) of Toro 2009, eqs. 4.6-4.7, and its derivative, eq. 4.37.
double ExactRiemann::pressure_function(double p, const GasState& s, double a,
                                       double* derivative) const {
  const double g = gamma_;
  if (p > s.p) {
    const double A = 2.0 / ((g + 1.0) * s.rho);
    const double B = (g - 1.0) / (g + 1.0) * s.p;
    const double q = std::sqrt(A / (p + B));
    *derivative = q * (1.0 - 0.5 * (p - s.p) / (p + B));
    return (p - s.p) * q;
  }
  const double ratio = p / s.p;
  *derivative = std::pow(ratio, -(g + 1.0) / (2.0 * g)) / (s.rho * a);
  return 2.0 * a / (g - 1.0) * (std::pow(ratio, (g - 1.0) / (2.0 * g)) - 1.0);
}

// Root of f(p) = f_L(p) + f_R(p) + u_R - u_L (Toro 2009, eq. 4.5). f is monotone increasing and
// concave, f(0) < 0 by the positivity condition, so the root is unique; Newton steps that leave
// the current bracket are replaced by bisection.
void ExactRiemann::solve_star_pressure() {
  const double g = gamma_;
  const double du = right_.u - left_.u;
  auto f = [&](double p, double* derivative) {
    double d_left = 0.0;
    double d_right = 0.0;
    const double value = pressure_function(p, left_, a_left_, &d_left) +
                         pressure_function(p, right_, a_right_, &d_right) + du;
    *derivative = d_left + d_right;
    return value;
  };

  // Initial guess, adaptive as in Toro 2009, sec. 4.3.2: the primitive-variable guess (eq. 4.47)
  // when the pressure ratio is small, else the two-rarefaction (eq. 4.46) or two-shock
  // (eq. 4.48) approximation.
  const double p_min = std::min(left_.p, right_.p);
  const double p_max = std::max(left_.p, right_.p);
  const double p_pv =
      std::max(0.0, 0.5 * (left_.p + right_.p) -
                        0.125 * du * (left_.rho + right_.rho) * (a_left_ + a_right_));
  double guess = p_pv;
  if (!(p_max / p_min <= 2.0 && p_min <= p_pv && p_pv <= p_max)) {
    if (p_pv < p_min) {
      const double z = (g - 1.0) / (2.0 * g);
      const double num = a_left_ + a_right_ - 0.5 * (g - 1.0) * du;
      const double den = a_left_ / std::pow(left_.p, z) + a_right_ / std::pow(right_.p, z);
      guess = std::pow(num / den, 1.0 / z);
    } else {
      const double gl =
          std::sqrt(2.0 / ((g + 1.0) * left_.rho) / (p_pv + (g - 1.0) / (g + 1.0) * left_.p));
      const double gr =
          std::sqrt(2.0 / ((g + 1.0) * right_.rho) / (p_pv + (g - 1.0) / (g + 1.0) * right_.p));
      guess = (gl * left_.p + gr * right_.p - du) / (gl + gr);
    }
  }

  double derivative = 0.0;
  double lo = 0.0;
  double hi = std::max(p_max, guess);
  while (f(hi, &derivative) < 0.0) {
    lo = hi;
    hi *= 2.0;
  }
  double p = (guess > lo && guess < hi) ? guess : 0.5 * (lo + hi);

  constexpr int max_iterations = 300;
  for (int it = 0; it < max_iterations; ++it) {
    const double value = f(p, &derivative);
    if (value == 0.0) {
      break;
    }
    if (value < 0.0) {
      lo = p;
    } else {
      hi = p;
    }
    double next = p - value / derivative;
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
    }
    const double change = std::abs(next - p);
    p = next;
    if (change <= 1e-15 * p || hi - lo <= 1e-15 * hi) {
      break;
    }
  }
  p_star_ = p;
}

GasState ExactRiemann::sample(double s) const {
  const double g = gamma_;
  const double g1 = 2.0 / (g + 1.0);
  const double g2 = (g - 1.0) / (g + 1.0);
  if (s <= u_star_) {
    if (s <= left_head_) {
      return left_;
    }
    if (s > left_tail_) {
      return {rho_star_left_, u_star_, p_star_};
    }
    // Inside the left rarefaction fan (Toro 2009, eq. 4.56).
    const double c = g1 + g2 / a_left_ * (left_.u - s);
    return {left_.rho * std::pow(c, 2.0 / (g - 1.0)),
            g1 * (a_left_ + 0.5 * (g - 1.0) * left_.u + s),
            left_.p * std::pow(c, 2.0 * g / (g - 1.0))};
  }
  if (s > right_head_) {
    return right_;
  }
  if (s <= right_tail_) {
    return {rho_star_right_, u_star_, p_star_};
  }
  // Inside the right rarefaction fan (Toro 2009, eq. 4.63).
  const double c = g1 - g2 / a_right_ * (right_.u - s);
  return {right_.rho * std::pow(c, 2.0 / (g - 1.0)),
          g1 * (-a_right_ + 0.5 * (g - 1.0) * right_.u + s),
          right_.p * std::pow(c, 2.0 * g / (g - 1.0))};
}

} // namespace shard::analysis
