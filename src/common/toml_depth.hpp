// The nesting of a TOML text, measured before it is parsed: the TOML library recurses once per
// level of a dotted key, table header, array or inline table, so a file nested some ten
// thousand levels deep (a few tens of kilobytes) would overflow the stack inside it. Internal.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace accelcal::detail {

/// Deeper than any file of ours needs (a plan's deepest key has four levels).
inline constexpr std::size_t kMaxTomlNesting = 64;

struct TomlDepth {
  std::size_t depth = 0;  ///< the deepest nesting found (1 for a plain key)
  std::size_t line = 0;   ///< where it first went past kMaxTomlNesting (1-based; 0: it did not)
  std::size_t column = 0;
};

/// Scans `text` outside strings and comments: each dot of a key, each '[' of a header and each
/// open array or inline table counts a level.
inline TomlDepth toml_depth(std::string_view text) {
  TomlDepth out;
  std::vector<char> open;  // the brackets of the value being read: '[' or '{'
  bool in_key = true;      // at a key (the line's start, a header, after '{' or ',' in one)
  bool in_header = false;
  std::size_t key_levels = 1;
  std::size_t line = 1, column = 0;
  auto note = [&](std::size_t d) {
    if (d > out.depth) out.depth = d;
    if (d > kMaxTomlNesting && out.line == 0) {
      out.line = line;
      out.column = column;
    }
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      if (open.empty()) {
        in_key = true;
        in_header = false;
        key_levels = 1;
      }
      continue;
    }
    if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      // A string, basic or literal, single- or multi-line: skipped to its end.
      const bool triple = text.substr(i, 3) == std::string_view(c == '"' ? "\"\"\"" : "'''");
      const std::size_t start = i + (triple ? 3 : 1);
      std::size_t k = start;
      while (k < text.size()) {
        if (c == '"' && text[k] == '\\') {
          k += 2;
          continue;
        }
        if (text[k] == '\n') {
          if (!triple) break;
          ++line;
          column = 0;
        }
        if (text[k] == c && (!triple || text.substr(k, 3) == text.substr(i, 3))) break;
        ++k;
      }
      i = k + (triple ? 2 : 0);
      continue;
    }
    if (in_key || in_header) {
      if (c == '.') note(++key_levels + open.size());
      if (c == '[' && !in_header && key_levels == 1 && open.empty()) {
        in_header = true;
        note(1);
        continue;
      }
      if (in_header && c == '[') continue;  // [[array of tables]]
      if (in_header && c == ']') continue;
      if (c == '=') {
        in_key = false;
        key_levels = 1;
      }
      continue;
    }
    if (c == '[' || c == '{') {
      open.push_back(c);
      note(open.size() + 1);
      if (c == '{') in_key = true;
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    } else if (c == ',' && !open.empty() && open.back() == '{') {
      in_key = true;
      key_levels = 1;
    }
  }
  return out;
}

}  // namespace accelcal::detail
