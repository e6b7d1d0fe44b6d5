#pragma once
// The damage models a deck can name (`[material.damage] type`): one entry per model in
// DamageModels (see model_list.hpp for what an entry provides). A damage entry also says whether
// it grows cracks (`crack_growth`: the deck keys crack_speed and crack_dimension apply) and how
// it couples (`couples_at_failure`, damage_model.hpp), reads its table with the material's
// strength at hand, makes its model with `make(settings, parameters, strength)` and registers
// the per-particle state it keeps with `add_fields(store, parameters)`.
#include <array>
#include <memory>
#include <string_view>

#include "shard/material/damage/cagnoux_glenn_damage.hpp"
#include "shard/material/damage/damage_model.hpp"
#include "shard/material/damage/grady_kipp_damage.hpp"
#include "shard/material/damage/johnson_cook_failure.hpp"
#include "shard/material/model_list.hpp"
#include "shard/material/strength/strength_models.hpp"

namespace shard::material {

// Deck type "none": D stays 0.
struct NoDamageParameters {};

struct NoDamage {
  using Parameters = NoDamageParameters;
  static constexpr std::string_view deck_type = "none";
  static constexpr std::array<std::string_view, 1> deck_keys{"type"};
  static constexpr bool crack_growth = false;
  static constexpr bool couples_at_failure = false;
  static Parameters read(const config::detail::TableReader&, const StrengthParameters&) {
    return {};
  }
  static std::unique_ptr<DamageModel> make(const DamageSettings&, const Parameters&,
                                           const StrengthParameters&) {
    return nullptr;
  }
  static void add_fields(core::ParticleStore&, const Parameters&) {}
};

using DamageModels = ModelList<NoDamage, GradyKippDamage, CagnouxGlennDamage, JohnsonCookFailure>;

// A material's damage as the deck gives it: the keys every model has, and the model's own.
struct DamageParameters : DamageSettings {
  DamageModels::Parameters model; // no damage unless the deck says otherwise
};

// The model, or nullptr without damage.
std::unique_ptr<DamageModel> make_damage_model(const DamageParameters& damage,
                                               const StrengthParameters& strength);

// Registers the per-particle state the material's damage model keeps (its entry's add_fields),
// in a store whose solid fields are registered and which holds no particles yet.
void add_damage_fields(core::ParticleStore& s, const DamageParameters& damage);

// Whether the material has a damage model (any but "none").
bool has_damage(const DamageParameters& damage);

// Whether the model couples only once the particle has failed (coupled_damage).
bool couples_at_failure(const DamageParameters& damage);

} // namespace shard::material
