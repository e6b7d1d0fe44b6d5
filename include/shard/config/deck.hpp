#pragma once
// Reading a deck: TOML text in, a validated Config out. Every problem (TOML syntax, unknown key,
// wrong type, missing key, value out of range, inconsistent cross-references) is reported as one
// DeckError that names the file, line and column of the offending key or value.
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "shard/config/config.hpp"

namespace shard::config {

class DeckError : public std::runtime_error {
public:
  // what() is "<path>:<line>:<col>: <message>", or "<path>: <message>" when where.line == 0
  // (the file itself is the problem, e.g. it cannot be opened). Always a single line.
  DeckError(const std::string& path, SourcePosition where, const std::string& message);

  const std::string& path() const noexcept { return path_; }
  SourcePosition where() const noexcept { return where_; }
  const std::string& message() const noexcept { return message_; }

private:
  std::string path_;
  SourcePosition where_;
  std::string message_;
};

// Reads and validates the deck at `path`. Throws DeckError (line 0, "cannot open ...") if the
// file cannot be read, and DeckError for every problem in its content.
//
// `overrides` are the command line's `--set key.path=value`, applied in order before the deck
// is validated: the key at the dotted path (a numeric segment indexes an array of tables or an
// array, e.g. body.1.velocity or body.1.velocity.0; a table the deck leaves out is made) takes
// the TOML value, or the text as a string where it is not a TOML value (sph.kernel=cubic-spline).
// A message about an override's key or value names the override.
Config load_deck(const std::string& path, std::span<const std::string> overrides = {});

// The overrides as output files store them, one per line, and back.
std::string join_overrides(std::span<const std::string> overrides);
std::vector<std::string> split_overrides(std::string_view text);

// Validates deck text; `path_for_messages` is used in error messages, stored as
// Config::deck_path, and its stem is the default output basename.
Config parse_deck(std::string_view text, const std::string& path_for_messages,
                  std::span<const std::string> overrides = {});

} // namespace shard::config
