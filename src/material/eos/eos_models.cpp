#include "shard/material/eos/eos_models.hpp"

#include <type_traits>

namespace shard::material {

std::unique_ptr<EquationOfState> make_equation_of_state(const EosParameters& params) {
  std::unique_ptr<EquationOfState> eos;
  EosModels::visit(params.model, [&]<class M>(const typename M::Parameters& p) {
    if constexpr (std::is_constructible_v<M, double, const typename M::Parameters&, double>)
      eos = std::make_unique<M>(params.rho0, p, params.p_min);
    else if constexpr (std::is_constructible_v<M, double, const typename M::Parameters&>)
      eos = std::make_unique<M>(params.rho0, p);
    else
      eos = std::make_unique<M>(p);
  });
  return eos;
}

bool has_compaction(const EosParameters& params) {
  bool compaction = false;
  EosModels::visit(params.model, [&]<class M>(const typename M::Parameters&) {
    if constexpr (requires { M::compaction; })
      compaction = M::compaction;
  });
  return compaction;
}

std::optional<double> bulk_sound_speed(const EosParameters& params) {
  std::optional<double> c0;
  EosModels::visit(params.model, [&]<class M>(const typename M::Parameters& p) {
    if constexpr (requires { p.c0; })
      c0 = p.c0;
  });
  return c0;
}

} // namespace shard::material
