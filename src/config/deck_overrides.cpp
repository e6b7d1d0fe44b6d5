// The command line's `--set key.path=value` overrides, applied to the parsed deck before it is
// validated, so that an override is read, range-checked and reported like the deck's own keys.
#include <charconv>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "deck_sections.hpp"
#include "shard/config/deck.hpp"

namespace shard::config::detail {

namespace {

// The value as a TOML string literal: every byte but '"' and '\' as it is, those escaped.
std::string basic_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + '"';
}

bool is_ascii(std::string_view text) {
  for (const char c : text)
    if (static_cast<unsigned char>(c) >= 0x80)
      return false;
  return true;
}

// The override's value as a node whose source is the override itself (so that a message about
// it names the override): its TOML value, or, when the text is not a TOML value (a bare word
// such as wendland-c4), the text as a string.
std::unique_ptr<toml::node> value_node(std::string_view text, const std::string& source) {
  const auto parsed = [&](const std::string& literal) -> std::unique_ptr<toml::node> {
    const std::string document = "value = " + literal + "\n";
    toml::table parsed_table;
    try {
      parsed_table = toml::parse(document, std::string_view(source));
    } catch (const toml::parse_error&) {
      return nullptr;
    }
    if (parsed_table.size() != 1)
      return nullptr;
    // Moved out, so that it keeps its source (a copy would not).
    return parsed_table.get("value")->visit([](auto&& value) -> std::unique_ptr<toml::node> {
      return toml::impl::make_node(std::move(value));
    });
  };
  // A non-ASCII character outside a string never reaches the TOML parser (see deck_text.cpp).
  if (is_ascii(text))
    if (auto node = parsed(std::string(text)))
      return node;
  return parsed(basic_string(text));
}

// A non-negative array index, or nothing.
std::optional<std::size_t> index_of(std::string_view segment) {
  std::size_t index = 0;
  const auto* end = segment.data() + segment.size();
  const auto [ptr, ec] = std::from_chars(segment.data(), end, index);
  if (segment.empty() || ec != std::errc{} || ptr != end)
    return std::nullopt;
  return index;
}

} // namespace

void apply_overrides(toml::table& root, std::span<const std::string> overrides,
                     const std::string& deck_path) {
  for (const std::string& o : overrides) {
    const std::string source = std::string(override_source_prefix) + o;
    const auto fail = [&](const std::string& message) {
      throw DeckError(deck_path, SourcePosition{}, source + ": " + message);
    };
    for (const char c : o)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f)
        fail("an override holds a control character");
    const auto equals = o.find('=');
    if (equals == std::string::npos || equals == 0)
      fail("an override is key.path=value");
    const std::string_view path(o.data(), equals);
    std::vector<std::string_view> segments;
    for (std::size_t begin = 0;;) {
      const auto dot = path.find('.', begin);
      segments.push_back(path.substr(begin, dot - begin));
      if (segments.back().empty())
        fail("empty key in '" + std::string(path) + "'");
      if (dot == std::string_view::npos)
        break;
      begin = dot + 1;
    }
    const std::string_view value_text = std::string_view(o).substr(equals + 1);
    auto value = value_node(value_text, source);
    if (value == nullptr)
      fail("the value is neither TOML nor a string");
    toml::node* at = &root;
    std::string walked;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const std::string_view segment = segments[k];
      const bool last = k + 1 == segments.size();
      const std::string here =
          walked.empty() ? std::string(segment) : walked + "." + std::string(segment);
      if (auto* table = at->as_table()) {
        if (last) {
          table->insert_or_assign(toml::key(segment, value->source()), std::move(*value));
          break;
        }
        if (table->get(segment) == nullptr) // a section or table the deck leaves out
          table->insert_or_assign(toml::key(segment, value->source()),
                                  std::move(*value_node("{}", source)));
        at = table->get(segment);
      } else if (auto* array = at->as_array()) {
        const auto index = index_of(segment);
        if (!index)
          fail("'" + walked + "' is an array: index it by number, e.g. " + walked + ".0");
        if (*index >= array->size())
          fail("'" + walked + "' has " + std::to_string(array->size()) + " element(s), so no " +
               std::string(segment));
        if (last) {
          array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(*index), std::move(*value));
          break;
        }
        at = array->get(*index);
      } else {
        fail("'" + walked + "' is a value, not a table");
      }
      walked = here;
    }
  }
}

} // namespace shard::config::detail

namespace shard::config {

std::string join_overrides(std::span<const std::string> overrides) {
  std::string out;
  for (const auto& o : overrides)
    out += o + "\n";
  return out;
}

std::vector<std::string> split_overrides(std::string_view text) {
  std::vector<std::string> out;
  while (!text.empty()) {
    const auto end = text.find('\n');
    out.emplace_back(text.substr(0, end));
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
  }
  return out;
}

} // namespace shard::config
