#pragma once
// Physics package: the artificial stress of Monaghan (2000) and Gray, Monaghan & Swift (2001),
// against the tensile instability: the pair tensor gains f_ij^n (R_i + R_j), with R_i the
// particle's artificial stress (material/solid_response.hpp), f_ij = W(r_ij, h_ij) / W(dx, h_ij),
// dx = h_ij / (h/dx) the reference spacing and n the mean of the two materials' exponents.
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "shard/core/field_set.hpp"
#include "shard/core/particle_store.hpp"
#include "shard/hydro/packages/pair_terms.hpp"
#include "shard/material/strength/symmetric_tensor.hpp"

namespace shard::hydro {

class ArtificialStress {
public:
  ArtificialStress() = default;
  // `exponent`: n per material.
  ArtificialStress(bool enabled, std::vector<double> exponent, double h_over_dx)
      : enabled_(enabled), exponent_(std::move(exponent)), dx_over_h_(1.0 / h_over_dx) {}

  bool enabled() const { return enabled_; }
  core::FieldSet fields() const {
    return enabled_ ? core::FieldSet{core::Field::artificial_stress} : core::FieldSet{};
  }

  core::FieldSet writes() const {
    return enabled_ ? core::FieldSet{core::Field::acceleration, core::Field::energy_rate}
                    : core::FieldSet{};
  }

  // T_ij += sign_j f_ij^n (R_i + R_j) (sign_j: -1 for the r-z axis ghosts, AxisymmetricTerms).
  template <class K, int D>
  void add(const core::ParticleStore& s, const PairGeometry<D>& pg, double (&T)[D][D]) const {
    using material::SymmetricTensor;
    const double hij = 0.5 * (pg.hi + pg.hj);
    const double fij = K::w(pg.r, hij) / K::w(dx_over_h_ * hij, hij);
    const double n = 0.5 * (exponent_[static_cast<std::size_t>(s.material[pg.i])] +
                            exponent_[static_cast<std::size_t>(s.material[pg.j])]);
    const double fn = std::pow(fij, n);
    const auto Ri = SymmetricTensor::load(&s.artificial_stress[pg.i * 6]);
    const auto Rj = SymmetricTensor::load(&s.artificial_stress[pg.j * 6]);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b)
        T[a][b] += pg.sign_j * fn * (Ri.at(a, b) + Rj.at(a, b));
  }

private:
  bool enabled_ = false;
  std::vector<double> exponent_;
  double dx_over_h_ = 1.0 / 1.3;
};

} // namespace shard::hydro
