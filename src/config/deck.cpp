// The deck schema: which sections and keys exist, their types, defaults and allowed ranges. This
// file reads the top level and calls the section readers (deck_sections.hpp) in order;
// docs/deck-reference.md documents the same schema for users; keep the two in step.
#include "shard/config/deck.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <sstream>

#include "deck_sections.hpp"

namespace shard::config {

namespace {

using detail::DeckContext;
using detail::join_quoted;
using detail::nearest;
using detail::TableReader;
using detail::toml_string;
using detail::type_name;

std::string one_line(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

std::string format_what(const std::string& path, SourcePosition where, const std::string& message) {
  if (where.line <= 0) {
    return one_line(path + ": " + message);
  }
  return one_line(path + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                  ": " + message);
}

// ---------------------------------------------------------------------------------------------
// Top level

constexpr std::array<std::string_view, 13> top_level_keys{
    "run",       "sph",      "time", "output",         "parallel", "checkpoint", "contact",
    "fragments", "material", "body", "energy_deposit", "boundary", "probe"};

bool is_array_section(std::string_view name) {
  return name == "material" || name == "body" || name == "energy_deposit" || name == "boundary" ||
         name == "probe";
}

// 'name', as messages quote a key.
std::string quoted_key(std::string_view name) {
  std::string quoted(1, '\'');
  quoted.append(name).push_back('\'');
  return quoted;
}

std::string header_of(std::string_view name, bool array) {
  std::string header(array ? "[[" : "[");
  header.append(name).append(array ? "]]" : "]");
  return header;
}

void check_top_level_keys(const DeckContext& deck, const toml::table& root) {
  std::vector<std::pair<const toml::key*, const toml::node*>> entries;
  for (const auto& [key, value] : root) {
    entries.emplace_back(&key, &value);
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto& pa = a.first->source().begin;
    const auto& pb = b.first->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  for (const auto& [key, value] : entries) {
    const std::string_view name = key->str();
    if (std::find(top_level_keys.begin(), top_level_keys.end(), name) != top_level_keys.end()) {
      continue;
    }
    std::string message;
    if (value->is_table()) {
      message = "unknown table [" + std::string(name) + "]";
    } else if (value->is_array_of_tables()) {
      message = "unknown table [[" + std::string(name) + "]]";
    } else {
      message = "unknown top-level key '" + std::string(name) + "'";
    }
    if (const auto suggestion = nearest(name, top_level_keys)) {
      message += "; did you mean " + header_of(*suggestion, is_array_section(*suggestion)) + "?";
    } else {
      message +=
          "; a deck has the tables [run], [sph], [time], [output], [parallel], [checkpoint], "
          "[contact], [fragments], "
          "[[material]], "
          "[[body]], [[energy_deposit]], [[boundary]] and [[probe]]";
    }
    deck.fail(key->source(), message);
  }
}

// A single-table section ([run], [sph], ...): absent is allowed unless `required`.
std::optional<TableReader> section(const DeckContext& deck, const toml::table& root,
                                   std::string_view name, bool required) {
  const toml::node* node = root.get(name);
  const std::string header = header_of(name, false);
  if (node == nullptr) {
    if (required) {
      deck.fail(SourcePosition{1, 1}, "missing required table " + header);
    }
    return std::nullopt;
  }
  const auto* table = node->as_table();
  if (table == nullptr) {
    std::string message =
        quoted_key(name) + " must be a table " + header + ", got " + std::string(type_name(*node));
    if (node->is_array_of_tables()) {
      message += " (write " + header + ", not [" + header + "])";
    }
    deck.fail(node->source(), message);
  }
  return TableReader(deck, *table, header);
}

// An array-of-tables section ([[material]], ...).
std::vector<TableReader> array_section(const DeckContext& deck, const toml::table& root,
                                       std::string_view name, bool required) {
  const toml::node* node = root.get(name);
  const std::string header = header_of(name, true);
  std::vector<TableReader> out;
  if (node == nullptr) {
    if (required) {
      deck.fail(SourcePosition{1, 1}, "missing required table " + header + " (at least one)");
    }
    return out;
  }
  const auto* array = node->as_array();
  if (array == nullptr) {
    std::string message = quoted_key(name) + " must be an array of tables " + header + ", got " +
                          std::string(type_name(*node));
    if (node->is_table()) {
      message += " (write " + header + ", not [" + std::string(name) + "])";
    }
    deck.fail(node->source(), message);
  }
  if (array->empty() && required) {
    deck.fail(node->source(), "at least one " + header + " is required");
  }
  for (const auto& element : *array) {
    const auto* table = element.as_table();
    if (table == nullptr) {
      deck.fail(element.source(), "every element of '" + std::string(name) + "' must be a table " +
                                      header + ", got " + std::string(type_name(element)));
    }
    out.emplace_back(deck, *table, header);
  }
  return out;
}

} // namespace

DeckError::DeckError(const std::string& path, SourcePosition where, const std::string& message)
    : std::runtime_error(format_what(path, where, message)), path_(path), where_(where),
      message_(one_line(message)) {}

Config parse_deck(std::string_view text, const std::string& path_for_messages,
                  std::span<const std::string> overrides) {
  Config config;
  config.deck_path = path_for_messages;
  config.deck_text = std::string(text);
  config.deck_overrides.assign(overrides.begin(), overrides.end());

  detail::check_ascii_outside_strings(text, path_for_messages);
  // The scan above follows TOML's lexical rules only as far as well-formed decks need: in a
  // malformed value such as 1."x" it may take a quote for the start of a string that toml++
  // reads as part of a bare value. A first parse of the all-ASCII image of the text reports any
  // syntax error without toml++ ever classifying a non-ASCII character; once it passes, every
  // non-ASCII character lies inside a string or comment and the real text is safe to parse.
  (void)detail::parse_toml(detail::ascii_image(text), path_for_messages);
  toml::table root = detail::parse_toml(text, path_for_messages);
  detail::apply_overrides(root, overrides, path_for_messages);

  DeckContext deck(path_for_messages);
  check_top_level_keys(deck, root);

  detail::read_run(deck, *section(deck, root, "run", true), config.run);
  if (const auto sph = section(deck, root, "sph", false)) {
    detail::read_sph(*sph, config.sph);
  } else if (cylindrical(config.run.geometry)) {
    config.sph.density = DensityMethod::continuity; // as read_sph does
  }
  if (const auto time = section(deck, root, "time", false)) {
    detail::read_time(*time, config.run, config.time);
  }
  if (const auto checkpoint = section(deck, root, "checkpoint", false)) {
    detail::read_checkpoint_section(*checkpoint, config.checkpoint);
  }
  if (const auto contact = section(deck, root, "contact", false)) {
    detail::read_contact(*contact, config.contact);
  }
  if (const auto par = section(deck, root, "parallel", false)) {
    detail::read_parallel(*par, config.parallel);
  }
  if (const auto fragments = section(deck, root, "fragments", false)) {
    detail::read_fragments(*fragments, config.fragments);
  }
  if (const auto output = section(deck, root, "output", false)) {
    detail::read_output(*output, path_for_messages, config.output);
  } else {
    config.output.basename = detail::default_basename(path_for_messages);
  }
  config.materials = detail::read_materials(array_section(deck, root, "material", true));
  config.bodies = detail::read_bodies(array_section(deck, root, "body", true), config.materials);
  config.deposits = detail::read_deposits(array_section(deck, root, "energy_deposit", false));
  config.boundaries = detail::read_boundaries(array_section(deck, root, "boundary", false));
  config.probes = detail::read_probes(array_section(deck, root, "probe", false), config.bodies);
  return config;
}

Config load_deck(const std::string& path, std::span<const std::string> overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw DeckError(path, SourcePosition{}, "cannot open: is a directory");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw DeckError(path, SourcePosition{},
                    std::string("cannot open") +
                        (err != 0 ? ": " + std::string(std::strerror(err)) : std::string()));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    throw DeckError(path, SourcePosition{}, "cannot open: read error");
  }
  return parse_deck(buffer.str(), path, overrides);
}

} // namespace shard::config
