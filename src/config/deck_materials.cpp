// The [[material]] tables: density, [material.eos] and [material.strength] (each model reads
// its own keys, material/model_list.hpp), [material.artificial_stress] and [material.damage].
#include "shard/config/deck.hpp"

#include <algorithm>
#include <type_traits>
#include <variant>

#include "shard/config/model_table.hpp"

#include "deck_sections.hpp"

namespace shard::config::detail {

// ---------------------------------------------------------------------------------------------
// [[material]]

namespace {

EosParameters read_eos(const TableReader& eos, double density) {
  EosParameters p;
  p.rho0 = density;
  p.model = detail::read_model_table<material::EosModels>(eos);
  // The tension cut-off, p_min <= 0, of the models that list it.
  p.p_min = eos.number_or("p_min", p.p_min, Range{Range::End::none, 0.0, closed_end, 0.0});
  return p;
}

StrengthParameters read_strength(const TableReader& t) {
  StrengthParameters p;
  p.model = detail::read_model_table<material::StrengthModels>(t);
  if (material::has_strength(p))
    p.shear_modulus = t.required_number("shear_modulus", greater_than(0.0));
  return p;
}

ArtificialStressParameters read_artificial_stress(const TableReader& t) {
  t.allow_only({"epsilon", "exponent"});
  ArtificialStressParameters p;
  p.epsilon = t.required_number("epsilon", interval(0.0, closed_end, 1.0, open_end));
  p.exponent = t.number_or("exponent", p.exponent, greater_than(0.0));
  return p;
}

// [material.damage]: the keys every damage model has, then each model's own.
DamageParameters read_damage(const TableReader& t, const StrengthParameters& strength) {
  DamageParameters p;
  const std::size_t index = model_table_index<material::DamageModels>(t);
  material::DamageModels::visit_index(index, [&]<class M>() {
    if (std::is_same_v<M, material::NoDamage>)
      return;
    if (!material::has_strength(strength)) {
      t.fail(*t.find("type"), t.key_in("type") + " " + toml_string(*t.string("type")) +
                                  " needs a [material.strength] other than hydrodynamic");
    }
    p.scale_shear_modulus = t.choice<bool>("shear_modulus", {{"constant", false}, {"scaled", true}})
                                .value_or(p.scale_shear_modulus);
    p.separation =
        t.choice<Separation>("separation", {{"none", Separation::none},
                                            {"sum-exclusion", Separation::sum_exclusion},
                                            {"smoothing-length", Separation::smoothing_length}})
            .value_or(p.separation);
    if (M::crack_growth) {
      p.crack_speed =
          t.number_or("crack_speed", p.crack_speed, interval(0.0, open_end, 1.0, closed_end));
      p.crack_dimension = t.deck().geometry_name() == "2d" ? 2 : 3;
      if (const auto d = t.integer("crack_dimension", interval(1.0, closed_end, 3.0, closed_end)))
        p.crack_dimension = static_cast<int>(*d);
    }
    p.model = M::read(t, strength);
  });
  return p;
}

} // namespace

std::vector<Material> read_materials(const std::vector<TableReader>& tables) {
  std::vector<Material> materials;
  for (const auto& t : tables) {
    t.allow_only({"name", "density", "eos", "strength", "artificial_stress", "damage"});
    Material m;
    m.where = t.where();
    m.name = t.required_string("name");
    for (const auto& other : materials) {
      if (other.name == m.name) {
        t.fail(*t.find("name"), "duplicate material name " + toml_string(m.name) +
                                    " in [[material]] (first defined at line " +
                                    std::to_string(other.where.line) + ")");
      }
    }
    m.density = t.required_number("density", greater_than(0.0));
    m.eos = read_eos(t.required_subtable("eos"), m.density);
    const auto* afc_eos = std::get_if<material::AfcEosParameters>(&m.eos.model);
    if (const auto strength = t.subtable("strength")) {
      m.strength = read_strength(*strength);
      auto* afc_strength = std::get_if<material::AfcStrengthParameters>(&m.strength.model);
      if ((afc_strength != nullptr) != (afc_eos != nullptr)) {
        strength->fail(*strength->find("type"),
                       strength->key_in("type") + " " + toml_string(*strength->string("type")) +
                           (afc_eos ? ": the AFC equation of state needs strength type \"afc\""
                                    : " needs the AFC equation of state (eos type \"afc\")"));
      }
      if (afc_strength) {
        afc_strength->eos = *afc_eos;
        afc_strength->rho0 = m.density;
      }
      if (material::has_strength(m.strength) &&
          std::holds_alternative<material::IdealGasParameters>(m.eos.model)) {
        strength->fail(*strength->find("type"),
                       strength->key_in("type") + " " + toml_string(*strength->string("type")) +
                           " needs a solid equation of state, but [[material]] " +
                           toml_string(m.name) + " has an ideal gas");
      }
    }
    if (const auto as = t.subtable("artificial_stress")) {
      m.artificial_stress = read_artificial_stress(*as);
    }
    if (afc_eos && !t.has("strength")) {
      t.fail_missing("strength");
    }
    if (const auto damage = t.subtable("damage")) {
      m.damage = read_damage(*damage, m.strength);
      if (std::holds_alternative<material::AfcStrengthParameters>(m.strength.model) &&
          material::has_damage(m.damage)) {
        damage->fail(*damage->find("type"), "[material.damage] cannot be combined with strength "
                                            "type \"afc\", which has its own damage (eq. 9)");
      }
    }
    materials.push_back(std::move(m));
  }
  return materials;
}

} // namespace shard::config::detail
