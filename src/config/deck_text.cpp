// The deck text before it is TOML: the ASCII guard and the parse.
#include "shard/config/deck.hpp"

#include <string>

#include "deck_sections.hpp"

namespace shard::config::detail {

// TOML allows non-ASCII characters only inside strings and comments (keys, numbers, booleans,
// dates and whitespace are ASCII). Rejecting them everywhere else before toml++ sees the text
// also keeps clear of toml++ 3.3's classification of non-ASCII whitespace, which is undefined
// behaviour for most of U+00A1..U+0499, U+2C8E..U+3087 and U+FB26..U+FEFE (it reaches an
// "unreachable" branch).
void check_ascii_outside_strings(std::string_view text, const std::string& path) {
  enum class State { plain, comment, basic, literal, multi_basic, multi_literal };
  State state = State::plain;
  // The number of equal quote characters from k on.
  const auto quote_run = [&](std::size_t k) {
    std::size_t n = 0;
    while (k + n < text.size() && text[k + n] == text[k])
      ++n;
    return n;
  };
  const auto non_ascii = [&](std::size_t k) {
    return k < text.size() && static_cast<unsigned char>(text[k]) >= 0x80;
  };
  // The line and column of byte k, for messages.
  const auto position = [&](std::size_t k) {
    int l = 1, col = 1;
    for (std::size_t q = 0; q < k; ++q) {
      if (text[q] == '\n') {
        ++l;
        col = 1;
      } else if ((static_cast<unsigned char>(text[q]) & 0xC0) != 0x80) {
        ++col; // characters, not UTF-8 continuation bytes
      }
    }
    return SourcePosition{l, col};
  };
  // A quote opens a string only where TOML has one: a quoted key or a value, i.e. after the
  // start of a line, '=', '[', '{', ',' or '.' (blanks between allowed). Elsewhere, as in a
  // malformed bare value, toml++ does not read it as a string either.
  const auto string_may_start = [&](std::size_t k) {
    while (k > 0 && (text[k - 1] == ' ' || text[k - 1] == '\t'))
      --k;
    if (k == 0)
      return true;
    const char before = text[k - 1];
    return before == '\n' || before == '=' || before == '[' || before == '{' || before == ',' ||
           before == '.';
  };
  const auto reject = [&](std::size_t k) {
    if (k == 0 && text.substr(0, 3) == "\xEF\xBB\xBF")
      throw DeckError(path, position(k),
                      "the file starts with a UTF-8 byte-order mark, which TOML does not allow "
                      "here; save the deck as UTF-8 without BOM");
    throw DeckError(path, position(k),
                    "TOML syntax error: a non-ASCII character outside a string or comment, or "
                    "escaped by a backslash (keys and values other than strings are ASCII)");
  };
  // The index of the last byte of the escape that starts with the backslash at k: the escaped
  // character, or for a line-ending backslash the blank run after it (whose first non-blank
  // character toml++ classifies, so it must be ASCII too).
  const auto after_escape = [&](std::size_t k) {
    if (non_ascii(k + 1))
      reject(k + 1);
    std::size_t q = k + 1;
    if (q < text.size() &&
        (text[q] == ' ' || text[q] == '\t' || text[q] == '\r' || text[q] == '\n')) {
      while (q + 1 < text.size() && (text[q + 1] == ' ' || text[q + 1] == '\t' ||
                                     text[q + 1] == '\r' || text[q + 1] == '\n'))
        ++q;
      if (non_ascii(q + 1))
        reject(q + 1);
    }
    return std::min(q, text.size() - 1);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    // TOML allows no control characters but tab, line feed and carriage return, anywhere.
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
      throw DeckError(path, position(i),
                      "TOML syntax error: a control character (code " +
                          std::to_string(static_cast<int>(static_cast<unsigned char>(c))) + ")");
    switch (state) {
    case State::plain:
      if (static_cast<unsigned char>(c) >= 0x80)
        reject(i);
      if (c == '#') {
        state = State::comment;
      } else if ((c == '"' || c == '\'') && string_may_start(i)) {
        if (quote_run(i) >= 3) {
          state = c == '"' ? State::multi_basic : State::multi_literal;
          i += 2;
        } else {
          state = c == '"' ? State::basic : State::literal;
        }
      }
      break;
    case State::comment:
      if (c == '\n')
        state = State::plain;
      break;
    case State::basic:
      if (c == '\\') {
        i = after_escape(i); // also throws for a non-ASCII escaped character
        if (i < text.size() && text[i] == '\n')
          state = State::plain; // an unterminated string: toml++ reports it
      } else if (c == '"' || c == '\n') {
        state = State::plain; // a newline ends it too: toml++ reports the error
      }
      break;
    case State::literal:
      if (c == '\'' || c == '\n')
        state = State::plain;
      break;
    case State::multi_basic:
      if (c == '\\') {
        i = after_escape(i);
      } else if (c == '"' && quote_run(i) >= 3) {
        // A run of 3 to 5 quotes closes the string (up to two of them are its content).
        i += std::min<std::size_t>(quote_run(i), 5) - 1;
        state = State::plain;
      }
      break;
    case State::multi_literal:
      if (c == '\'' && quote_run(i) >= 3) {
        i += std::min<std::size_t>(quote_run(i), 5) - 1;
        state = State::plain;
      }
      break;
    }
  }
}

// The text with every non-ASCII character (a UTF-8 lead byte and its continuation bytes, or a
// stray byte) replaced by '?', which TOML allows only inside strings and comments. Lines and
// columns stay those of the original characters.
std::string ascii_image(std::string_view text) {
  std::string ascii;
  ascii.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      ascii.push_back(text[i]);
      continue;
    }
    ascii.push_back('?');
    if (byte >= 0xC0)
      while (i + 1 < text.size() && (static_cast<unsigned char>(text[i + 1]) & 0xC0) == 0x80)
        ++i;
  }
  return ascii;
}

toml::table parse_toml(std::string_view text, const std::string& path) {
  try {
    return toml::parse(text, std::string_view(path));
  } catch (const toml::parse_error& e) {
    throw DeckError(path, position_of(e.source().begin),
                    "TOML syntax error: " + std::string(e.description()));
  }
}

} // namespace shard::config::detail
