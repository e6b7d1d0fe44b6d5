#pragma once
// Typed, checked access to one TOML table of a deck. Every accessor either returns a value that
// has the right type and lies in the stated range, or throws a DeckError that points at the
// offending key or value (or, for a missing key, at the header of the table that lacks it).
// Used by the deck loader and by each model, which reads its own table (its deck schema).
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "shard/config/config.hpp"
#include "shard/config/deck.hpp"

namespace shard::config::detail {

// Levenshtein distance, ignoring ASCII case.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word` if it is within min(3, max(1, |word| / 2)) edits, else empty.
std::optional<std::string_view> nearest(std::string_view word,
                                        std::span<const std::string_view> candidates);

// "'a', 'b', 'c'" or "\"a\", \"b\"" (quote is ' or ").
std::string join_quoted(std::span<const std::string_view> words, char quote);

// A string value as it would appear in TOML, escaped and shortened for a one-line message.
std::string toml_string(std::string_view s);

// Shortest round-trip decimal form of x ("1.5", "3e-05", "2").
std::string format_number(double x);

SourcePosition position_of(const toml::source_position& p);

// The source name of the nodes of a command-line override, "--set key.path=value": a message
// about them names the override instead of a line of the deck (deck_overrides.cpp).
inline constexpr std::string_view override_source_prefix = "--set ";

// "string", "integer", "float", "boolean", "table", "array", ...
std::string_view type_name(const toml::node& node);

// An allowed interval for a number: each end is absent, open or closed.
struct Range {
  enum class End { none, open, closed };
  End lower_end = End::none;
  double lower = 0.0;
  End upper_end = End::none;
  double upper = 0.0;

  bool contains(double x) const;
  // e.g. "0 < cfl < 1", "spacing > 0", "0 <= jitter < 0.5"
  std::string describe(std::string_view key) const;
};

constexpr Range any_value() {
  return {};
}
constexpr Range greater_than(double a) {
  return {Range::End::open, a, Range::End::none, 0.0};
}
constexpr Range at_least(double a) {
  return {Range::End::closed, a, Range::End::none, 0.0};
}
constexpr Range interval(double a, Range::End lower_end, double b, Range::End upper_end) {
  return {lower_end, a, upper_end, b};
}

// Deck-wide state shared by the table readers.
class DeckContext {
public:
  explicit DeckContext(std::string path) : path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  [[noreturn]] void fail(SourcePosition where, const std::string& message) const;
  [[noreturn]] void fail(const toml::source_region& where, const std::string& message) const;

  // Set once [run] geometry is known; vectors are checked against it.
  void set_geometry(std::string name, int dim) {
    geometry_name_ = std::move(name);
    dim_ = dim;
  }
  int dim() const { return dim_; }
  const std::string& geometry_name() const { return geometry_name_; }

private:
  std::string path_;
  std::string geometry_name_ = "3d";
  int dim_ = 3;
};

class TableReader {
public:
  // `name` is how messages refer to the table, e.g. "[sph]" or "[[body]].shape".
  TableReader(const DeckContext& deck, const toml::table& table, std::string name)
      : deck_(&deck), table_(&table), name_(std::move(name)) {}

  const toml::table& table() const { return *table_; }
  const std::string& name() const { return name_; }
  const DeckContext& deck() const { return *deck_; }
  // The table header (or the opening brace of an inline table).
  SourcePosition where() const { return position_of(table_->source().begin); }

  // Rejects every key not in `allowed`, in document order, suggesting the nearest allowed key.
  void allow_only(std::span<const std::string_view> allowed) const;
  void allow_only(std::initializer_list<std::string_view> allowed) const {
    allow_only(std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }

  const toml::node* find(std::string_view key) const { return table_->get(key); }
  bool has(std::string_view key) const { return find(key) != nullptr; }
  // The node for `key`; if it is absent, fails at this table's header.
  const toml::node& require(std::string_view key) const;

  // "key 'end_time' in [run]"
  std::string key_in(std::string_view key) const;

  [[noreturn]] void fail(const toml::node& at, const std::string& message) const;
  [[noreturn]] void fail_missing(std::string_view key) const;

  // Numbers: integer or float accepted, must be finite and in `range`.
  std::optional<double> number(std::string_view key, const Range& range = any_value()) const;
  double number_or(std::string_view key, double fallback, const Range& range = any_value()) const;
  double required_number(std::string_view key, const Range& range = any_value()) const;
  double to_number(const toml::node& node, std::string_view key, const Range& range) const;

  std::optional<std::int64_t> integer(std::string_view key, const Range& range = any_value()) const;

  std::optional<bool> boolean(std::string_view key) const;

  // Non-empty strings.
  std::optional<std::string> string(std::string_view key) const;
  std::string required_string(std::string_view key) const;

  // One of `names`; returns the index of the match.
  std::optional<std::size_t> choice_index(std::string_view key,
                                          std::span<const std::string_view> names) const;
  template <class E>
  std::optional<E> choice(std::string_view key,
                          std::initializer_list<std::pair<std::string_view, E>> options) const {
    std::vector<std::string_view> names;
    names.reserve(options.size());
    for (const auto& option : options) {
      names.push_back(option.first);
    }
    const auto index = choice_index(key, names);
    if (!index) {
      return std::nullopt;
    }
    return (options.begin() + static_cast<std::ptrdiff_t>(*index))->second;
  }

  // An array of exactly `n` finite numbers, padded with zeros to three components. If
  // `per_dimension`, the message for a wrong length names the geometry.
  std::optional<Vec3> vector(std::string_view key, std::size_t n, bool per_dimension) const;
  // A vector with one component per dimension of the geometry.
  std::optional<Vec3> position(std::string_view key) const {
    return vector(key, static_cast<std::size_t>(deck_->dim()), true);
  }
  Vec3 required_position(std::string_view key) const;
  // A non-zero vector per dimension, normalised to unit length.
  std::optional<Vec3> direction(std::string_view key) const;

  // A sub-table (inline or not), named "<this name>.<key>" in messages.
  std::optional<TableReader> subtable(std::string_view key) const;
  TableReader required_subtable(std::string_view key) const;

private:
  const DeckContext* deck_;
  const toml::table* table_;
  std::string name_;
};

} // namespace shard::config::detail
