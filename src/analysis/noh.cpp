#include "shard/analysis/noh.hpp"

#include <cmath>
#include <stdexcept>

namespace shard::analysis {

NohSolution::NohSolution(double gamma, int dim, double rho0, double v0)
    : gamma_(gamma), dim_(dim), rho0_(rho0), v0_(v0) {
  if (!(std::isfinite(gamma) && gamma > 1.0)) {
    throw std::invalid_argument("NohSolution: gamma must be finite and > 1");
  }
  if (dim < 1 || dim > 3) {
    throw std::invalid_argument("NohSolution: dim must be 1, 2 or 3");
  }
  if (!(std::isfinite(rho0) && rho0 > 0.0)) {
    throw std::invalid_argument("NohSolution: rho0 must be finite and > 0");
  }
  if (!(std::isfinite(v0) && v0 > 0.0)) {
    throw std::invalid_argument("NohSolution: v0 must be finite and > 0");
  }
}

double NohSolution::shock_radius(double t) const {
  if (!(std::isfinite(t) && t >= 0.0)) {
    throw std::invalid_argument("NohSolution: t must be finite and >= 0");
  }
  return shock_speed() * t;
}

// rho = rho0 ((gamma + 1) / (gamma - 1))^d behind the shock (Noh 1987).
double NohSolution::post_shock_density() const {
  return rho0_ * std::pow((gamma_ + 1.0) / (gamma_ - 1.0), dim_);
}

// p = (gamma - 1) rho e with e = v0^2 / 2: the inflow kinetic energy is fully thermalised.
double NohSolution::post_shock_pressure() const {
  return (gamma_ - 1.0) * post_shock_density() * post_shock_energy();
}

NohSolution::Point NohSolution::at(double r, double t) const {
  if (!(std::isfinite(r) && r >= 0.0)) {
    throw std::invalid_argument("NohSolution: r must be finite and >= 0");
  }
  const double radius = shock_radius(t);
  if (t == 0.0) {
    return {rho0_, -v0_, 0.0, 0.0};
  }
  if (r < radius) {
    return {post_shock_density(), 0.0, post_shock_pressure(), post_shock_energy()};
  }
  // Ahead of the shock the cold gas converges freely: mass conservation along the straight
  // trajectories r(t) = r0 - v0 t gives rho = rho0 (1 + v0 t / r)^(d - 1) (Noh 1987).
  return {rho0_ * std::pow(1.0 + v0_ * t / r, dim_ - 1), -v0_, 0.0, 0.0};
}

} // namespace shard::analysis
