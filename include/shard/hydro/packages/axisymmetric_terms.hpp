#pragma once
// Physics package: the axisymmetric (r-z) geometry of the solid form (theory manual, section 12).
// The sums are planar SPH in the r-z plane with the ring masses m and the areal density
// eta = 2 pi r rho (Brookshaw 1985): the pair terms use eta in place of rho, and
// - the mirror ghosts carry f_j m_j, f_j = r'/r (-m on the axis), the linear extension of eta
//   across the mirror (Garcia-Senz et al. 2009); viscosity and artificial stress act with
//   |f_j| m_j. The pairs with these ghosts are not antisymmetric: their energy rate
//   m_i (v_i . a_ij + du_ij) goes to the axis energy correction (axis_energy.hpp);
// - with the summed density the stress terms are m_j (r_i/r_j A_i + r_j/r_i A_j), the i part the
//   derivative of that density; continuity keeps m_j (A_i + A_j);
// - the hoop terms: the force -sigma_tt / (rho r) e_r and its work sigma_tt v_r / (rho r), which
//   cancel in the total energy; the continuity sum gave d(eta)/dt, and rho = eta / (2 pi r);
// - the time-step limit dt |v_r| / r <= cfl (a particle next to the axis moving at the sound
//   speed would otherwise cross its own radius in a step).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "shard/core/field_set.hpp"
#include "shard/core/particle_store.hpp"
#include "shard/hydro/axis_energy.hpp"
#include "shard/hydro/packages/pair_terms.hpp"
#include "shard/material/strength/symmetric_tensor.hpp"

namespace shard::hydro {

class AxisymmetricTerms {
public:
  AxisymmetricTerms() = default;
  AxisymmetricTerms(bool cylindrical, bool continuity, double cfl)
      : cylindrical_(cylindrical), continuity_(continuity), cfl_(cfl) {}

  // The neighbours' fields it reads (none beyond the ring radii, which follow the positions) and
  // the rates its hoop terms write.
  core::FieldSet fields() const { return {}; }
  core::FieldSet writes() const {
    return cylindrical_ ? core::FieldSet{core::Field::acceleration, core::Field::energy_rate,
                                         core::Field::velocity_gradient}
                        : core::FieldSet{};
  }

  // This evaluation's 2 pi r (signed) and mass factor f of every particle present, nullptr in
  // planar geometry, and the axis energy budget (nullptr: not recorded).
  void bind(const double* ring, const double* mass_factor, AxisEnergyBudget* budget) {
    ring_ = ring;
    mass_factor_ = mass_factor;
    budget_ = budget;
  }
  bool active() const { return ring_ != nullptr; }

  // The density of the pair terms for every particle present: rho, or eta = 2 pi r rho.
  const double* pair_density(const core::ParticleStore& s) {
    if (ring_ == nullptr)
      return s.rho.data();
    eta_.resize(s.size());
    for (std::size_t k = 0; k < s.size(); ++k)
      eta_[k] = s.rho[k] * ring_[k];
    return eta_.data();
  }
  double mass_factor(std::size_t j) const {
    return mass_factor_ != nullptr ? mass_factor_[j] : 1.0;
  }
  // r_i / r_j of the stress terms with the summed density, else 1.
  double stress_ratio(std::size_t i, std::size_t j) const {
    return ring_ != nullptr && !continuity_ ? ring_[i] / ring_[j] : 1.0;
  }

  // The energy rate of i's pairs with the ghosts whose mass factor is not 1.
  struct AxisPairs {
    double rate = 0.0;
    bool any = false;
  };
  template <int D>
  void pair_work(const core::ParticleStore& s, const PairGeometry<D>& pg, const double (&f)[D],
                 const double (&w)[D], AxisPairs& axis) const {
    if (pg.f_j != 1.0)
      for (int a = 0; a < D; ++a)
        axis.rate += s.m[pg.i] * (s.v[pg.i * D + a] * f[a] - pg.dv[a] * w[a]);
    axis.any = axis.any || pg.f_j != 1.0;
  }
  void store(std::size_t i, const AxisPairs& axis) const {
    if (budget_ == nullptr)
      return;
    budget_->imbalance[i] = axis.rate;
    budget_->pool[i] = axis.any ? 1 : 0;
  }

  // The hoop terms of particle i (2D only) into its sums; returns v_r / r, the theta-theta
  // strain rate (0 off the geometry, and on the axis).
  template <int D>
  double hoop(const core::ParticleStore& s, std::size_t i, ParticleSums<D>& sum) const {
    const double r = s.x[i * D];
    if (ring_ == nullptr || !(r > 0.0))
      return 0.0;
    const double sigma_tt = s.stress_deviator[i * 6 + material::SymmetricTensor::zz] - s.p[i];
    const double hoop_rate = s.v[i * D] / r;
    sum.acc[0] -= sigma_tt / (s.rho[i] * r);
    sum.du += sigma_tt * hoop_rate / s.rho[i];
    sum.drho = sum.drho / ring_[i] - s.rho[i] * hoop_rate;
    return hoop_rate;
  }
  // Particle i's time step dt_i (0: none yet) limited by its hoop rate.
  double time_step(double dt_i, double hoop_rate) const {
    if (hoop_rate == 0.0)
      return dt_i;
    const double limit = cfl_ / std::abs(hoop_rate);
    return std::min(dt_i > 0.0 ? dt_i : limit, limit);
  }

private:
  bool cylindrical_ = false;
  bool continuity_ = false;
  double cfl_ = 0.3;
  const double* ring_ = nullptr;
  const double* mass_factor_ = nullptr;
  AxisEnergyBudget* budget_ = nullptr;
  std::vector<double> eta_;
};

} // namespace shard::hydro
