#pragma once
// Physics package: Coulomb friction at rigid walls (solid form). The pair forces from a wall's
// mirror ghosts are the wall's push on particle i, a_w; its normal part a_n = max(a_w . n, 0)
// bounds a friction a_f = -min(mu a_n, |v_t| / dt_i) v_t/|v_t| against the tangential velocity
// v_t (the stick limit dt_i is the particle's Courant step), and the work it removes,
// -a_f . v_i, heats the particle, so that the total energy is kept.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "shard/config/config.hpp"
#include "shard/core/particle_store.hpp"
#include "shard/hydro/packages/pair_terms.hpp"

namespace shard::hydro {

class WallFriction {
public:
  WallFriction() = default;
  // `boundaries`: indexed like the ghost boundaries (boundary/ghost_boundaries.hpp).
  WallFriction(const std::vector<config::Boundary>& boundaries, int dim) {
    for (const auto& b : boundaries) {
      Wall w;
      if (b.type == config::BoundaryType::wall) {
        w.mu = b.friction;
        for (int d = 0; d < dim; ++d)
          w.n[d] = b.normal[static_cast<std::size_t>(d)];
      }
      any_ = any_ || w.mu > 0.0;
      walls_.push_back(w);
    }
  }

  // Whether any wall has friction.
  bool any() const { return any_; }
  // The neighbours' fields it reads (none: it takes the wall ghosts' push from the loop) and the
  // rates it writes.
  core::FieldSet fields() const { return {}; }
  core::FieldSet writes() const {
    return any_ ? core::FieldSet{core::Field::acceleration, core::Field::energy_rate}
                : core::FieldSet{};
  }
  // After the ghosts were made: the store index of the first boundary ghost and, for each, the
  // [[boundary]] index of the wall it images (-1 for other images).
  void bind_ghosts(std::size_t first_ghost, std::vector<int> ghost_wall) {
    base_ = first_ghost;
    ghost_wall_ = std::move(ghost_wall);
  }

  // The wall push on particle i, collected over its pairs.
  template <int D> struct Push {
    double a[D] = {};
    int wall = -1;
  };

  // The pair's force f on i, when j images a wall with friction.
  template <int D> void collect(std::size_t j, const double (&f)[D], Push<D>& push) const {
    if (ghost_wall_.empty() || j < base_)
      return;
    const int w = ghost_wall_[j - base_];
    if (w < 0 || walls_[static_cast<std::size_t>(w)].mu <= 0.0)
      return;
    push.wall = w;
    for (int a = 0; a < D; ++a)
      push.a[a] += f[a];
  }

  // The friction on particle i and its heat, with i's time step dt_i.
  template <int D>
  void apply(const core::ParticleStore& s, std::size_t i, const Push<D>& push, double dt_i,
             ParticleSums<D>& sum) const {
    if (push.wall < 0)
      return;
    const Wall& wl = walls_[static_cast<std::size_t>(push.wall)];
    const double* v = &s.v[i * D];
    double an = 0.0, vn = 0.0;
    for (int d = 0; d < D; ++d) {
      an += push.a[d] * wl.n[d];
      vn += v[d] * wl.n[d];
    }
    double vt[D], vt2 = 0.0;
    for (int d = 0; d < D; ++d) {
      vt[d] = v[d] - vn * wl.n[d];
      vt2 += vt[d] * vt[d];
    }
    if (!(an > 0.0 && vt2 > 0.0))
      return;
    const double speed = std::sqrt(vt2);
    const double af = std::min(wl.mu * an, dt_i > 0.0 ? speed / dt_i : 0.0);
    for (int d = 0; d < D; ++d) {
      sum.acc[d] -= af * vt[d] / speed;
      sum.du += af * vt[d] / speed * v[d];
    }
  }

private:
  struct Wall {
    double n[3] = {0.0, 0.0, 0.0};
    double mu = 0.0;
  };
  std::vector<Wall> walls_;
  bool any_ = false;
  std::size_t base_ = 0;
  std::vector<int> ghost_wall_;
};

} // namespace shard::hydro
