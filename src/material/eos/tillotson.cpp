#include "shard/material/eos/tillotson.hpp"

#include <cmath>
#include <stdexcept>

#include "shard/config/deck_reader.hpp"

namespace shard::material {

// The sound speed is floored at this fraction of sqrt(A/rho0) (see AnalyticEquationOfState).
constexpr double cs_floor_fraction = 1e-3;

Tillotson::Tillotson(double rho0, const TillotsonParameters& params, double p_min)
    : AnalyticEquationOfState(p_min, rho0 > 0.0 && params.A > 0.0
                                         ? cs_floor_fraction * std::sqrt(params.A / rho0)
                                         : 0.0),
      rho0_(rho0), m_(params) {
  if (!(rho0 > 0.0 && params.A > 0.0 && params.e0 > 0.0 && params.e_iv > 0.0))
    throw std::invalid_argument("tillotson: rho0, A, e0 and e_iv must be positive");
  if (!(params.B >= 0.0 && params.a >= 0.0 && params.b >= 0.0 && params.alpha >= 0.0 &&
        params.beta >= 0.0))
    throw std::invalid_argument("tillotson: B, a, b, alpha and beta must be non-negative");
  if (!(params.e_cv > params.e_iv))
    throw std::invalid_argument("tillotson: e_cv must exceed e_iv");
}

// With omega = 1 + e/(e0 eta^2): d omega/drho = -2 (omega - 1)/rho, d omega/de = 1/(e0 eta^2),
// so d(b rho e/omega)/drho = b e/omega + 2 b e (omega - 1)/omega^2 and
// d(b rho e/omega)/de = b rho/omega - b rho (omega - 1)/omega^2.

PressureDerivatives Tillotson::compressed(double rho, double u) const {
  const double eta = rho / rho0_;
  const double mu = eta - 1.0;
  const double omega = 1.0 + u / (m_.e0 * eta * eta);
  const double f = m_.a + m_.b / omega;
  const double w = (omega - 1.0) / (omega * omega);
  return {f * rho * u + m_.A * mu + m_.B * mu * mu,
          f * u + 2.0 * m_.b * u * w + (m_.A + 2.0 * m_.B * mu) / rho0_, f * rho - m_.b * rho * w};
}

PressureDerivatives Tillotson::expanded(double rho, double u) const {
  const double eta = rho / rho0_;
  const double mu = eta - 1.0;
  const double z = 1.0 / eta - 1.0;
  const double dz_drho = -rho0_ / (rho * rho);
  const double omega = 1.0 + u / (m_.e0 * eta * eta);
  const double w = (omega - 1.0) / (omega * omega);
  const double x = std::exp(-m_.alpha * z * z); // dX/drho = -2 alpha z X dz/drho
  const double y = std::exp(-m_.beta * z);      // dY/drho = -beta Y dz/drho
  const double bracket = m_.b * rho * u / omega + m_.A * mu * y;
  const double dbracket_drho =
      m_.b * u / omega + 2.0 * m_.b * u * w + m_.A * y / rho0_ - m_.A * mu * m_.beta * y * dz_drho;
  const double dbracket_du = m_.b * rho / omega - m_.b * rho * w;
  return {m_.a * rho * u + bracket * x,
          m_.a * u + dbracket_drho * x - bracket * 2.0 * m_.alpha * z * x * dz_drho,
          m_.a * rho + dbracket_du * x};
}

PressureDerivatives Tillotson::pressure(double rho, double u) const {
  if (rho >= rho0_ || u <= m_.e_iv)
    return compressed(rho, u);
  if (u >= m_.e_cv)
    return expanded(rho, u);
  // Hybrid: linear in e between the two branches (Melosh 1989, appendix II).
  const auto c = compressed(rho, u);
  const auto e = expanded(rho, u);
  const double span = m_.e_cv - m_.e_iv;
  const double we = (u - m_.e_iv) / span;
  const double wc = (m_.e_cv - u) / span;
  return {we * e.p + wc * c.p, we * e.dp_drho + wc * c.dp_drho,
          we * e.dp_du + wc * c.dp_du + (e.p - c.p) / span};
}

Tillotson::Parameters Tillotson::read(const config::detail::TableReader& eos) {
  using config::detail::at_least;
  using config::detail::greater_than;
  Parameters m;
  m.A = eos.required_number("A", greater_than(0.0));
  m.B = eos.required_number("B", at_least(0.0));
  m.a = eos.required_number("a", at_least(0.0));
  m.b = eos.required_number("b", at_least(0.0));
  m.alpha = eos.required_number("alpha", at_least(0.0));
  m.beta = eos.required_number("beta", at_least(0.0));
  m.e0 = eos.required_number("e0", greater_than(0.0));
  m.e_iv = eos.required_number("e_iv", greater_than(0.0));
  m.e_cv = eos.required_number("e_cv", greater_than(0.0));
  if (!(m.e_cv > m.e_iv)) {
    eos.fail(*eos.find("e_cv"), eos.key_in("e_cv") +
                                    " must exceed e_iv = " + config::detail::format_number(m.e_iv) +
                                    ", got " + config::detail::format_number(m.e_cv));
  }
  return m;
}

} // namespace shard::material
