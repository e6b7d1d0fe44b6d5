#include "shard/material/strength/strength_models.hpp"

#include <variant>

namespace shard::material {

std::unique_ptr<StrengthModel> make_strength_model(const StrengthParameters& params) {
  std::unique_ptr<StrengthModel> model;
  StrengthModels::visit(params.model, [&]<class M>(const typename M::Parameters& p) {
    model = M::make(params.shear_modulus, p);
  });
  return model;
}

bool has_strength(const StrengthParameters& params) {
  return !std::holds_alternative<HydrodynamicParameters>(params.model);
}

} // namespace shard::material
