#include "shard/config/deck_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

namespace shard::config::detail {

namespace {

char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

std::string format_value(const toml::node& node) {
  if (const auto* i = node.as_integer()) {
    return std::to_string(i->get());
  }
  if (const auto* f = node.as_floating_point()) {
    return format_number(f->get());
  }
  if (const auto* s = node.as_string()) {
    return toml_string(s->get());
  }
  if (const auto* b = node.as_boolean()) {
    return b->get() ? "true" : "false";
  }
  return std::string(type_name(node));
}

} // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string_view> nearest(std::string_view word,
                                        std::span<const std::string_view> candidates) {
  // At most 3 edits, and at most half the word, so that short words get no far-fetched match.
  const std::size_t max_distance =
      std::min<std::size_t>(3, std::max<std::size_t>(1, word.size() / 2));
  std::optional<std::string_view> best;
  std::size_t best_distance = max_distance + 1;
  for (const auto candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

std::string join_quoted(std::span<const std::string_view> words, char quote) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) {
      out += ", ";
    }
    out += quote;
    out += words[i];
    out += quote;
  }
  return out;
}

std::string toml_string(std::string_view s) {
  constexpr std::size_t max_shown = 60;
  std::string out = "\"";
  std::size_t shown = 0;
  for (const char c : s) {
    if (shown == max_shown) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      constexpr std::array<char, 16> hex{'0', '1', '2', '3', '4', '5', '6', '7',
                                         '8', '9', 'A', 'B', 'C', 'D', 'E', 'F'};
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 0xf];
    } else {
      out += c;
    }
    ++shown;
  }
  out += '"';
  return out;
}

std::string format_number(double x) {
  if (std::isnan(x)) {
    return "nan";
  }
  if (std::isinf(x)) {
    return x > 0 ? "inf" : "-inf";
  }
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return std::string(buffer.data(), result.ptr);
}

SourcePosition position_of(const toml::source_position& p) {
  return {static_cast<int>(p.line), static_cast<int>(p.column)};
}

std::string_view type_name(const toml::node& node) {
  switch (node.type()) {
  case toml::node_type::table:
    return "table";
  case toml::node_type::array:
    return "array";
  case toml::node_type::string:
    return "string";
  case toml::node_type::integer:
    return "integer";
  case toml::node_type::floating_point:
    return "float";
  case toml::node_type::boolean:
    return "boolean";
  case toml::node_type::date:
    return "date";
  case toml::node_type::time:
    return "time";
  case toml::node_type::date_time:
    return "date-time";
  case toml::node_type::none:
    break;
  }
  return "nothing";
}

bool Range::contains(double x) const {
  const bool lower_ok = lower_end == End::none || (lower_end == End::open ? x > lower : x >= lower);
  const bool upper_ok = upper_end == End::none || (upper_end == End::open ? x < upper : x <= upper);
  return lower_ok && upper_ok;
}

std::string Range::describe(std::string_view key) const {
  const auto op = [](End e) { return e == End::open ? " < " : " <= "; };
  std::string out;
  if (lower_end != End::none && upper_end != End::none) {
    out = format_number(lower) + op(lower_end) + std::string(key) + op(upper_end) +
          format_number(upper);
  } else if (lower_end != End::none) {
    out = std::string(key) + (lower_end == End::open ? " > " : " >= ") + format_number(lower);
  } else if (upper_end != End::none) {
    out = std::string(key) + op(upper_end) + format_number(upper);
  }
  return out;
}

void DeckContext::fail(SourcePosition where, const std::string& message) const {
  throw DeckError(path_, where, message);
}

void DeckContext::fail(const toml::source_region& where, const std::string& message) const {
  // A node of a `--set` override is reported by the override, not by a line of the deck.
  if (where.path != nullptr && where.path->starts_with(override_source_prefix))
    throw DeckError(path_, SourcePosition{}, *where.path + ": " + message);
  fail(position_of(where.begin), message);
}

void TableReader::allow_only(std::span<const std::string_view> allowed) const {
  std::vector<std::pair<const toml::key*, const toml::node*>> entries;
  for (const auto& [key, value] : *table_) {
    entries.emplace_back(&key, &value);
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto& pa = a.first->source().begin;
    const auto& pb = b.first->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  for (const auto& [key, value] : entries) {
    const std::string_view name = key->str();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) {
      continue;
    }
    std::string message = "unknown key '" + std::string(name) + "' in " + name_;
    if (const auto suggestion = nearest(name, allowed)) {
      message += "; did you mean '" + std::string(*suggestion) + "'?";
    } else {
      message += "; valid keys: " + join_quoted(allowed, '\'');
    }
    deck_->fail(key->source(), message);
  }
}

const toml::node& TableReader::require(std::string_view key) const {
  const toml::node* node = find(key);
  if (node == nullptr) {
    fail_missing(key);
  }
  return *node;
}

std::string TableReader::key_in(std::string_view key) const {
  return "key '" + std::string(key) + "' in " + name_;
}

void TableReader::fail(const toml::node& at, const std::string& message) const {
  deck_->fail(at.source(), message);
}

void TableReader::fail_missing(std::string_view key) const {
  deck_->fail(where(), "missing required key '" + std::string(key) + "' in " + name_);
}

double TableReader::to_number(const toml::node& node, std::string_view key,
                              const Range& range) const {
  double x = 0.0;
  if (const auto* i = node.as_integer()) {
    x = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    x = f->get();
  } else {
    fail(node, key_in(key) + " must be a number, got " + std::string(type_name(node)));
  }
  if (!std::isfinite(x)) {
    fail(node, key_in(key) + " must be a finite number, got " + format_number(x));
  }
  if (!range.contains(x)) {
    fail(node,
         key_in(key) + " must satisfy " + range.describe(key) + ", got " + format_value(node));
  }
  return x;
}

std::optional<double> TableReader::number(std::string_view key, const Range& range) const {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return std::nullopt;
  }
  return to_number(*node, key, range);
}

double TableReader::number_or(std::string_view key, double fallback, const Range& range) const {
  return number(key, range).value_or(fallback);
}

double TableReader::required_number(std::string_view key, const Range& range) const {
  return to_number(require(key), key, range);
}

std::optional<std::int64_t> TableReader::integer(std::string_view key, const Range& range) const {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return std::nullopt;
  }
  const auto* i = node->as_integer();
  if (i == nullptr) {
    fail(*node, key_in(key) + " must be an integer, got " + std::string(type_name(*node)));
  }
  if (!range.contains(static_cast<double>(i->get()))) {
    fail(*node, key_in(key) + " must satisfy " + range.describe(key) + ", got " +
                    std::to_string(i->get()));
  }
  return i->get();
}

std::optional<bool> TableReader::boolean(std::string_view key) const {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return std::nullopt;
  }
  const auto* b = node->as_boolean();
  if (b == nullptr) {
    fail(*node,
         key_in(key) + " must be a boolean (true or false), got " + std::string(type_name(*node)));
  }
  return b->get();
}

std::optional<std::string> TableReader::string(std::string_view key) const {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return std::nullopt;
  }
  const auto* s = node->as_string();
  if (s == nullptr) {
    fail(*node, key_in(key) + " must be a string, got " + std::string(type_name(*node)));
  }
  if (s->get().empty()) {
    fail(*node, key_in(key) + " must not be empty");
  }
  return s->get();
}

std::string TableReader::required_string(std::string_view key) const {
  require(key);
  return *string(key);
}

std::optional<std::size_t>
TableReader::choice_index(std::string_view key, std::span<const std::string_view> names) const {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return std::nullopt;
  }
  const auto* s = node->as_string();
  if (s == nullptr) {
    fail(*node, key_in(key) + " must be a string, one of " + join_quoted(names, '"') + ", got " +
                    std::string(type_name(*node)));
  }
  const std::string_view value = s->get();
  const auto it = std::find(names.begin(), names.end(), value);
  if (it != names.end()) {
    return static_cast<std::size_t>(it - names.begin());
  }
  std::string message =
      key_in(key) + " must be one of " + join_quoted(names, '"') + ", got " + toml_string(value);
  if (const auto suggestion = nearest(value, names)) {
    message += "; did you mean \"" + std::string(*suggestion) + "\"?";
  }
  fail(*node, message);
}

std::optional<Vec3> TableReader::vector(std::string_view key, std::size_t n,
                                        bool per_dimension) const {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return std::nullopt;
  }
  const std::string count = std::to_string(n) + (n == 1 ? " number" : " numbers");
  const std::string note =
      per_dimension ? " (one per dimension, geometry is \"" + deck_->geometry_name() + "\")" : "";
  const auto* array = node->as_array();
  if (array == nullptr) {
    fail(*node, key_in(key) + " must be an array of " + count + note + ", got " +
                    std::string(type_name(*node)));
  }
  if (array->size() != n) {
    fail(*node, key_in(key) + " must have exactly " + count + note + ", got " +
                    std::to_string(array->size()));
  }
  Vec3 v{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const toml::node& element = *array->get(i);
    const std::string what =
        "component " + std::to_string(i + 1) + " of key '" + std::string(key) + "' in " + name_;
    if (const auto* integer = element.as_integer()) {
      v[i] = static_cast<double>(integer->get());
    } else if (const auto* f = element.as_floating_point()) {
      v[i] = f->get();
    } else {
      fail(element, what + " must be a number, got " + std::string(type_name(element)));
    }
    if (!std::isfinite(v[i])) {
      fail(element, what + " must be a finite number, got " + format_number(v[i]));
    }
  }
  return v;
}

Vec3 TableReader::required_position(std::string_view key) const {
  require(key);
  return *position(key);
}

std::optional<Vec3> TableReader::direction(std::string_view key) const {
  auto v = position(key);
  if (!v) {
    return std::nullopt;
  }
  const double norm = std::sqrt((*v)[0] * (*v)[0] + (*v)[1] * (*v)[1] + (*v)[2] * (*v)[2]);
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    fail(*find(key), key_in(key) + " must be a non-zero vector");
  }
  for (double& c : *v) {
    c /= norm;
  }
  return v;
}

std::optional<TableReader> TableReader::subtable(std::string_view key) const {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return std::nullopt;
  }
  const auto* table = node->as_table();
  if (table == nullptr) {
    fail(*node, key_in(key) + " must be a table (e.g. " + std::string(key) + " = { ... }), got " +
                    std::string(type_name(*node)));
  }
  return TableReader(*deck_, *table, name_ + "." + std::string(key));
}

TableReader TableReader::required_subtable(std::string_view key) const {
  require(key);
  return *subtable(key);
}

} // namespace shard::config::detail
