#pragma once
// The fields of the rate evaluation by name: what a physics package declares it reads from other
// particles (and one exchange refreshes in the halo of other ranks' particles and the boundary
// ghosts), and the rates it writes for each particle. A FieldSet is a set of them; the packages'
// sets are joined with |.
#include <bitset>
#include <cstddef>
#include <initializer_list>

namespace shard::core {

// How a field transforms under a mirror: a point, a vector (the normal component flips), a
// symmetric tensor (6 components, H t H) or a general 3 x 3 matrix (9 components, H t H), or a
// scalar (copied).
enum class FieldKind { point, scalar, vector, symmetric_tensor, matrix };

enum class Field : std::size_t {
  position,
  velocity,
  smoothing_length,
  active,
  density,
  internal_energy,
  pressure,
  sound_speed,
  velocity_divergence,
  velocity_curl,
  velocity_reconstruction_gradient, // the viscosity's limited reconstruction, 3 x 3
  stress_deviator,
  artificial_stress,
  gradient_correction,
  damage,
  contact_normal,
  // Rates, written for the real particles only (never exchanged).
  acceleration,
  energy_rate,
  density_rate,
  xsph_velocity,
  velocity_gradient,
  interface_force,
  count
};

class FieldSet {
public:
  constexpr FieldSet() = default;
  FieldSet(std::initializer_list<Field> fields) {
    for (const Field f : fields)
      insert(f);
  }
  void insert(Field f) { bits_.set(static_cast<std::size_t>(f)); }
  bool contains(Field f) const { return bits_.test(static_cast<std::size_t>(f)); }
  bool empty() const { return bits_.none(); }
  FieldSet& operator|=(const FieldSet& o) {
    bits_ |= o.bits_;
    return *this;
  }
  friend FieldSet operator|(FieldSet a, const FieldSet& b) { return a |= b; }
  friend bool operator==(const FieldSet&, const FieldSet&) = default;

private:
  std::bitset<static_cast<std::size_t>(Field::count)> bits_;
};

} // namespace shard::core
