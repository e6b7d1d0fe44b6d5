#include "shard/material/eos/reference_isentrope.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shard::material {

namespace {

constexpr double lowest_ratio = 0.5; // rho / rho0 at the grid's ends
constexpr double highest_ratio = 3.0;
constexpr int intervals_per_rho0 = 2000; // grid spacing rho0 / 2000

} // namespace

ReferenceIsentrope::ReferenceIsentrope(const EquationOfState& eos, double rho0) {
  if (!(rho0 > 0.0))
    throw std::invalid_argument("reference isentrope: rho0 must be positive");
  step_ = rho0 / intervals_per_rho0;
  const auto below =
      static_cast<std::size_t>(std::lround((1.0 - lowest_ratio) * intervals_per_rho0));
  const auto above =
      static_cast<std::size_t>(std::lround((highest_ratio - 1.0) * intervals_per_rho0));
  rho_first_ = rho0 - static_cast<double>(below) * step_;
  u_.assign(below + above + 1, 0.0);
  slope_.assign(u_.size(), 0.0);
  const auto slope = [&eos](double rho, double u) { return eos.evaluate(rho, u).p / (rho * rho); };
  // RK4 from the reference node outwards, up in density and down.
  const auto integrate = [&](std::size_t from, std::size_t count, int direction) {
    double u = 0.0;
    std::size_t k = from;
    for (std::size_t n = 0; n < count; ++n) {
      const double rho = rho_first_ + static_cast<double>(k) * step_;
      const double d = direction * step_;
      const double k1 = slope(rho, u);
      const double k2 = slope(rho + 0.5 * d, u + 0.5 * d * k1);
      const double k3 = slope(rho + 0.5 * d, u + 0.5 * d * k2);
      const double k4 = slope(rho + d, u + d * k3);
      u += d * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
      k = direction > 0 ? k + 1 : k - 1;
      u_[k] = u;
    }
  };
  integrate(below, above, +1);
  integrate(below, below, -1);
  for (std::size_t k = 0; k < u_.size(); ++k)
    slope_[k] = slope(rho_first_ + static_cast<double>(k) * step_, u_[k]);
}

double ReferenceIsentrope::energy(double rho) const {
  const double x = (rho - rho_first_) / step_;
  const std::size_t last = u_.size() - 1;
  if (x <= 0.0)
    return u_.front() + slope_.front() * (rho - rho_first_);
  if (x >= static_cast<double>(last))
    return u_.back() + slope_.back() * (rho - (rho_first_ + static_cast<double>(last) * step_));
  const auto k = std::min(static_cast<std::size_t>(x), last - 1);
  const double t = x - static_cast<double>(k);
  // Cubic Hermite basis on [k, k + 1].
  const double t2 = t * t, t3 = t2 * t;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * u_[k] + (t3 - 2.0 * t2 + t) * step_ * slope_[k] +
         (-2.0 * t3 + 3.0 * t2) * u_[k + 1] + (t3 - t2) * step_ * slope_[k + 1];
}

} // namespace shard::material
