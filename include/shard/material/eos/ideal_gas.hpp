#pragma once
// Ideal gas: p = (gamma - 1) rho u, c = sqrt(gamma p / rho).
#include <array>
#include <string_view>

#include "shard/material/eos/equation_of_state.hpp"

namespace shard::config::detail {
class TableReader;
}

namespace shard::material {

// Deck type "ideal-gas".
struct IdealGasParameters {
  double gamma = 1.4; // ratio of specific heats, > 1
};

class IdealGas final : public EquationOfState {
public:
  // The model's entry in the registry (eos_models.hpp) and its deck schema.
  using Parameters = IdealGasParameters;
  static constexpr std::string_view deck_type = "ideal-gas";
  static constexpr std::array<std::string_view, 2> deck_keys{"type", "gamma"};
  static Parameters read(const config::detail::TableReader& eos);

  explicit IdealGas(const IdealGasParameters& p);
  EosState evaluate(double rho, double u) const override;
  double gamma() const { return gamma_; }

private:
  double gamma_;
};

} // namespace shard::material
