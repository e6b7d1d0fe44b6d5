#pragma once
// The equations of state a deck can name (`[material.eos] type`): one entry per model in
// EosModels (see model_list.hpp for what a model class provides).
#include <limits>
#include <memory>
#include <optional>

#include "shard/material/eos/afc_pressure.hpp"
#include "shard/material/eos/equation_of_state.hpp"
#include "shard/material/eos/ideal_gas.hpp"
#include "shard/material/eos/mie_gruneisen.hpp"
#include "shard/material/eos/tillotson.hpp"
#include "shard/material/eos/us_up.hpp"
#include "shard/material/model_list.hpp"

namespace shard::material {

using EosModels = ModelList<IdealGas, MieGruneisen, UsUp, Tillotson, AfcPressure>;

// A material's equation of state as the deck gives it.
struct EosParameters {
  double rho0 = 0.0; // kg/m^3, reference density: the material's `density`
  // Pa, tension cut-off p = max(p, p_min) of the models that list "p_min"; -inf: none.
  double p_min = -std::numeric_limits<double>::infinity();
  EosModels::Parameters model; // an ideal gas unless the deck says otherwise
};

std::unique_ptr<EquationOfState> make_equation_of_state(const EosParameters& params);

// Whether the model's pressure depends on the largest compression reached (a model class says
// so with `static constexpr bool compaction = true`).
bool has_compaction(const EosParameters& params);

// c0, the intercept of the Hugoniot's Us-up line, for the models that have one.
std::optional<double> bulk_sound_speed(const EosParameters& params);

} // namespace shard::material
