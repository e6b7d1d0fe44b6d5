#pragma once
// The deck table of a model kind (`[material.eos]`): its `type` names one model of the kind's
// registry (material/model_list.hpp), whose own schema reads the rest.
#include <algorithm>
#include <cstddef>
#include <string_view>
#include <vector>

#include "shard/config/deck_reader.hpp"

namespace shard::config::detail {

// The index in List of the model the table's `type` names, once the table is known to hold only
// that model's keys. Without a type, a key that no model has is the first error (it may be the
// misspelt type).
template <class List> std::size_t model_table_index(const TableReader& t) {
  if (!t.has("type")) {
    std::vector<std::string_view> keys;
    for (std::size_t i = 0; i < List::deck_types.size(); ++i) {
      List::visit_index(i, [&]<class M>() {
        for (const auto key : M::deck_keys)
          if (std::find(keys.begin(), keys.end(), key) == keys.end())
            keys.push_back(key);
      });
    }
    t.allow_only(keys);
    t.fail_missing("type");
  }
  const std::size_t index = *t.choice_index("type", List::deck_types);
  List::visit_index(index, [&]<class M>() { t.allow_only(M::deck_keys); });
  return index;
}

// The parameters of the model the table names, read by its schema, M::read(t, context...).
template <class List, class... Context>
typename List::Parameters read_model_table(const TableReader& t, const Context&... context) {
  typename List::Parameters p;
  List::visit_index(model_table_index<List>(t), [&]<class M>() { p = M::read(t, context...); });
  return p;
}

} // namespace shard::config::detail
