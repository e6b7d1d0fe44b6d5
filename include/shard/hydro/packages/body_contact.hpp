#pragma once
// Physics package: contact between bodies ([contact]).
//
// Penalty method: a pair of particles of different bodies has no SPH interaction; closer than
// their mean spacing d = (h_i + h_j) / (2 h/dx) it is pushed apart along the interface normal
// n_ij = (c_j - c_i)/|c_j - c_i| (c the contact normals of the density pass; antisymmetric in
// i, j, so momentum is conserved; normal to the surface, so that the particle-scale bumps of two
// sliding lattices give no tangential force) by a penalty force, and damped by the pair
// viscosity,
//   F_n = kappa mu_ij c_ij^2 (d - r_ij) / d^2 n_ij,   mu_ij = m_i m_j / (m_i + m_j),
// (kappa = 1 is about the material's own stiffness), with Coulomb friction against the
// tangential relative velocity v_t = v_ij - (v_ij . n_ij) n_ij,
// |F_t| = min(mu |F_n + F_visc|, mu_ij |v_t| / dt_ij) (F_visc the viscous push along n_ij). The
// work of the normal force on the pair's relative motion, (F_n + F_visc) v_ij . n_ij, is taken
// from the two particles' internal energies in equal halves, as the pressure and viscosity terms
// of the sums do, and the heat of friction, |F_t| |v_t|, is shared equally: the total energy is
// conserved.
//
// No-tension interface: pairs of different bodies take part in the sums but for those in
// tension (p_i + p_j < 0), which are left out.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "shard/config/config.hpp"
#include "shard/core/field_set.hpp"
#include "shard/core/particle_store.hpp"
#include "shard/hydro/packages/pair_terms.hpp"

namespace shard::hydro {

class BodyContact {
public:
  BodyContact() = default;
  BodyContact(const config::ContactSection& contact, double h_over_dx, double cfl)
      : penalty_(contact.enabled && contact.method == config::ContactMethod::penalty),
        no_tension_(contact.enabled && contact.method == config::ContactMethod::no_tension),
        stiffness_(contact.stiffness), friction_(contact.friction), h_over_dx_(h_over_dx),
        cfl_(cfl) {}

  bool penalty() const { return penalty_; }
  bool no_tension() const { return no_tension_; }
  // The neighbours' fields the penalty's pairs read.
  core::FieldSet fields() const {
    return penalty_ ? core::FieldSet{core::Field::contact_normal, core::Field::sound_speed}
                    : core::FieldSet{};
  }
  // The rates its terms write (the no-tension interface only leaves pairs out).
  core::FieldSet writes() const {
    return penalty_ ? core::FieldSet{core::Field::acceleration, core::Field::energy_rate}
                    : core::FieldSet{};
  }
  // The fields the density pass reads from the neighbours besides their positions: the contact
  // normals weigh them by m / rho, so with continuity density their integrated rho of this step.
  core::FieldSet density_fields(bool continuity) const {
    return penalty_ && continuity ? core::FieldSet{core::Field::density} : core::FieldSet{};
  }

  // Whether the pair is the penalty's alone (particles of different bodies).
  bool takes(const core::ParticleStore& s, std::size_t i, std::size_t j) const {
    return penalty_ && s.body[i] != s.body[j];
  }
  // Whether a no-tension interface leaves the pair out of the sums.
  bool excludes(const core::ParticleStore& s, std::size_t i, std::size_t j) const {
    return no_tension_ && s.p[i] + s.p[j] < 0.0 && s.body[i] != s.body[j];
  }

  // The penalty force of the pair on i (per unit mass, also recorded as interface force) and its
  // heating. `visc_mg`: m_j g_ij Pi_ij of the pair viscosity. Always inlined: a call would take
  // the address of the loop's sums and keep them out of registers for every pair.
  template <int D>
  [[gnu::always_inline]] void force(const core::ParticleStore& s, const PairGeometry<D>& pg,
                                    double visc_mg, ParticleSums<D>& sum) const {
    const std::size_t i = pg.i, j = pg.j;
    const double d = 0.5 * (s.h[i] + s.h[j]) / h_over_dx_;
    if (pg.r >= d)
      return;
    double n[D], norm2 = 0.0;
    for (int a = 0; a < D; ++a) {
      n[a] = s.contact_normal[j * D + a] - s.contact_normal[i * D + a];
      norm2 += n[a] * n[a];
    }
    if (norm2 == 0.0)
      return;
    const double norm = std::sqrt(norm2);
    double xn = 0.0, vn = 0.0;
    for (int a = 0; a < D; ++a) {
      n[a] /= norm;
      xn += pg.dx[a] * n[a];
      vn += pg.dv[a] * n[a];
    }
    const double mi = s.m[i], mj = s.m[j];
    const double mu = mi * mj / (mi + mj);
    const double c = 0.5 * (s.cs[i] + s.cs[j]);
    const double fn = stiffness_ * mu * c * c * (d - pg.r) / (d * d); // N
    const double f_visc = -mi * visc_mg * xn; // N, the pair viscosity's push along n
    double vt[D], vt2 = 0.0;
    for (int a = 0; a < D; ++a) {
      vt[a] = pg.dv[a] - vn * n[a];
      vt2 += vt[a] * vt[a];
    }
    const double vt_norm = std::sqrt(vt2);
    double ft = 0.0; // N, magnitude of the friction force, against v_t
    if (friction_ > 0.0 && vt2 > 0.0) {
      const double dt = cfl_ * 0.5 * (s.h[i] + s.h[j]) / c;
      ft = std::min(friction_ * std::max(fn + f_visc, 0.0), mu * vt_norm / dt);
    }
    double acc[D] = {};
    for (int a = 0; a < D; ++a) {
      acc[a] += (fn + f_visc) / mi * n[a];
      if (ft > 0.0)
        acc[a] -= ft / mi * vt[a] / vt_norm;
    }
    sum.du += -0.5 * (fn + f_visc) * vn / mi + (ft > 0.0 ? 0.5 * ft * vt_norm / mi : 0.0);
    for (int a = 0; a < D; ++a) {
      sum.acc[a] += acc[a];
      sum.interface[a] += acc[a];
    }
  }

private:
  bool penalty_ = false, no_tension_ = false;
  double stiffness_ = 1.0, friction_ = 0.0;
  double h_over_dx_ = 1.3, cfl_ = 0.3;
};

} // namespace shard::hydro
