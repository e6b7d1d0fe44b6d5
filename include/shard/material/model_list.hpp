#pragma once
// A registry of interchangeable models (equations of state, strength models): the list of model
// classes a deck can name by its `type`. Each model class M provides
//   M::Parameters  its constants, in SI units;
//   M::deck_type   the deck's name for it ("mie-gruneisen");
//   M::deck_keys   every key its deck table may hold, "type" first;
//   M::read        its deck schema: the checked Parameters from its table;
// so that adding a model is its own file(s) plus one entry in its kind's list.
#include <array>
#include <cstddef>
#include <string_view>
#include <utility>
#include <variant>

namespace shard::material {

template <class... M> struct ModelList {
  // The parameters of whichever model was chosen; the alternatives in list order.
  using Parameters = std::variant<typename M::Parameters...>;

  static constexpr std::array<std::string_view, sizeof...(M)> deck_types{M::deck_type...};

  // f.template operator()<Model>() for the model at `index` of the list.
  template <class F> static void visit_index(std::size_t index, F&& f) {
    std::size_t i = 0;
    ((i++ == index ? (f.template operator()<M>(), 0) : 0), ...);
  }
  // f.template operator()<Model>(parameters) for the model whose parameters `p` holds.
  template <class F> static void visit(const Parameters& p, F&& f) {
    visit_index(p.index(), [&]<class Model>() {
      f.template operator()<Model>(std::get<typename Model::Parameters>(p));
    });
  }
};

} // namespace shard::material
