#pragma once
// Physics package: damage in the sums (seed 000). A pair with a fully damaged member (D >= 1)
// whose material asks for it takes no part in any of the sums while p_i + p_j < 0: the particle
// resists compression but not tension. (Damage itself grows point-wise after the step,
// material/damage/damage_response.hpp, which also gives its time-step limit.)
#include <cstddef>
#include <utility>
#include <vector>

#include "shard/core/field_set.hpp"
#include "shard/core/particle_store.hpp"

namespace shard::hydro {

class SumExclusion {
public:
  SumExclusion() = default;
  // `per_material`: whether the material's failed particles leave the sums in tension; none
  // (empty, or every entry 0) disables the package.
  explicit SumExclusion(std::vector<char> per_material) : flag_(std::move(per_material)) {
    for (const char f : flag_)
      active_ = active_ || f != 0;
  }

  bool active() const { return active_; }
  core::FieldSet fields() const {
    return active_ ? core::FieldSet{core::Field::damage, core::Field::pressure} : core::FieldSet{};
  }
  // It only leaves pairs out: it writes no rate of its own.
  core::FieldSet writes() const { return {}; }
  // The damage of every particle present, this evaluation.
  void bind(const double* damage) { damage_ = active_ ? damage : nullptr; }

  bool excludes(const core::ParticleStore& s, std::size_t i, std::size_t j) const {
    if (damage_ == nullptr || !(s.p[i] + s.p[j] < 0.0))
      return false;
    const auto failed = [&](std::size_t k) {
      return damage_[k] >= 1.0 && flag_[static_cast<std::size_t>(s.material[k])] != 0;
    };
    return failed(i) || failed(j);
  }

private:
  std::vector<char> flag_;
  bool active_ = false;
  const double* damage_ = nullptr;
};

} // namespace shard::hydro
