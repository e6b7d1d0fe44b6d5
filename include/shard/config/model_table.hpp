#pragma once
// The deck table of a model kind (`[material.eos]`): its `type` names one model of the kind's
// registry (material/model_list.hpp), whose own schema reads the rest.
#include <algorithm>
#include <string_view>
#include <vector>

#include "shard/config/deck_reader.hpp"

namespace shard::config::detail {

template <class List> typename List::Parameters read_model_table(const TableReader& t) {
  if (!t.has("type")) {
    // Without a type, a key that no model has is the first error (it may be the misspelt type).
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
  typename List::Parameters p;
  List::visit_index(*t.choice_index("type", List::deck_types), [&]<class M>() {
    t.allow_only(M::deck_keys);
    p = M::read(t);
  });
  return p;
}

} // namespace shard::config::detail
