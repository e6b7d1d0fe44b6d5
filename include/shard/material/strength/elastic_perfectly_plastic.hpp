#pragma once
// Elastic-perfectly-plastic strength: constant shear modulus G and constant von Mises yield
// stress Y0 (Wilkins 1964). With Y0 = +inf it is a linear elastic solid (deck type "elastic").
#include <array>
#include <limits>
#include <memory>
#include <string_view>

#include "shard/material/strength/strength_model.hpp"

namespace shard::config::detail {
class TableReader;
}

namespace shard::material {

class ElasticPerfectlyPlastic final : public StrengthModel {
public:
  ElasticPerfectlyPlastic(double shear_modulus, double yield_stress)
      : StrengthModel(shear_modulus), yield_stress_(yield_stress) {}
  double flow_stress(const StrengthState&) const override { return yield_stress_; }

private:
  double yield_stress_;
};

// The registry entries (strength_models.hpp) of its two deck types and their schemas.
struct ElasticParameters {};

struct Elastic {
  using Parameters = ElasticParameters;
  static constexpr std::string_view deck_type = "elastic";
  static constexpr std::array<std::string_view, 2> deck_keys{"type", "shear_modulus"};
  static Parameters read(const config::detail::TableReader&) { return {}; }
  static std::unique_ptr<StrengthModel> make(double shear_modulus, const Parameters&) {
    return std::make_unique<ElasticPerfectlyPlastic>(shear_modulus,
                                                     std::numeric_limits<double>::infinity());
  }
};

struct ElasticPlasticParameters {
  double yield_stress = std::numeric_limits<double>::infinity(); // Pa, > 0
};

struct ElasticPlastic {
  using Parameters = ElasticPlasticParameters;
  static constexpr std::string_view deck_type = "elastic-plastic";
  static constexpr std::array<std::string_view, 3> deck_keys{"type", "shear_modulus",
                                                             "yield_stress"};
  static Parameters read(const config::detail::TableReader& strength);
  static std::unique_ptr<StrengthModel> make(double shear_modulus, const Parameters& p) {
    return std::make_unique<ElasticPerfectlyPlastic>(shear_modulus, p.yield_stress);
  }
};

} // namespace shard::material
