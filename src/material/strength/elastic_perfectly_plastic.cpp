#include "shard/material/strength/elastic_perfectly_plastic.hpp"

#include "shard/config/deck_reader.hpp"

namespace shard::material {

ElasticPlastic::Parameters ElasticPlastic::read(const config::detail::TableReader& strength) {
  Parameters p;
  p.yield_stress = strength.required_number("yield_stress", config::detail::greater_than(0.0));
  return p;
}

} // namespace shard::material
