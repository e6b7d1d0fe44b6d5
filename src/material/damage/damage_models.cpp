#include "shard/material/damage/damage_models.hpp"

#include <variant>

namespace shard::material {

std::unique_ptr<DamageModel> make_damage_model(const DamageParameters& damage,
                                               const StrengthParameters& strength) {
  std::unique_ptr<DamageModel> model;
  DamageModels::visit(damage.model, [&]<class M>(const typename M::Parameters& p) {
    model = M::make(damage, p, strength);
  });
  return model;
}

void add_damage_fields(core::ParticleStore& s, const DamageParameters& damage) {
  DamageModels::visit(damage.model,
                      [&]<class M>(const typename M::Parameters& p) { M::add_fields(s, p); });
}

bool has_damage(const DamageParameters& damage) {
  return !std::holds_alternative<NoDamageParameters>(damage.model);
}

bool couples_at_failure(const DamageParameters& damage) {
  bool at_failure = false;
  DamageModels::visit(damage.model, [&]<class M>(const typename M::Parameters&) {
    at_failure = M::couples_at_failure;
  });
  return at_failure;
}

} // namespace shard::material
