#include "rampart/compare/case/toml_depth.hpp"

#include <string>
#include <vector>

#include "rampart/compare/core/output.hpp"

namespace rampart::compare {
namespace {

struct DepthScan {
  std::string_view text;
  std::size_t at = 0;
  std::size_t line = 1;
  std::size_t header = 0;     // levels of the current [table] header
  std::vector<char> open;     // '[' arrays and '{' inline tables
  bool in_key = true;         // reading a key (line start, after '{' or ',')
  std::size_t key_parts = 0;  // dotted parts of the key being read
  std::size_t key_start = 0;

  std::size_t depth() const { return header + open.size() + key_parts; }

  bool starts(std::string_view s) const {
    return text.substr(at, s.size()) == s;
  }

  // Skips a string starting at `at` (basic, literal, or either multi-line).
  void skip_string() {
    const char q = text[at];
    const std::string_view triple = q == '"' ? "\"\"\"" : "'''";
    const bool multi = starts(triple);
    at += multi ? 3 : 1;
    while (at < text.size()) {
      const char c = text[at];
      if (c == '\n') {
        ++line;
        if (!multi) return;  // unterminated: the parser will say so
      }
      if (c == '\\' && q == '"') {
        at += 2;
        continue;
      }
      if (multi ? starts(triple) : c == q) {
        at += multi ? 3 : 1;
        // A multi-line string may end in up to two more quotes.
        while (multi && at < text.size() && text[at] == q) ++at;
        return;
      }
      ++at;
    }
  }

  void new_key() {
    in_key = true;
    key_parts = 1;
    key_start = at;
  }

  [[noreturn]] void too_deep(std::string_view source) const {
    std::size_t from = key_start;
    while (from < at &&
           (text[from] == '[' || text[from] == '{' || text[from] == ' '))
      ++from;
    std::string key(
        text.substr(from, std::min<std::size_t>(40, at - from + 1)));
    for (char& c : key)
      if (c == '\n' || c == '\r') c = ' ';
    throw InputError(std::string(source) + ":" + std::to_string(line) +
                         ": nesting deeper than " +
                         std::to_string(kMaxTomlDepth) +
                         " levels (tables, dotted keys, arrays, inline "
                         "tables) at '" +
                         key +
                         "...'; no key of the "
                         "schema has more than 3",
                     key.substr(0, key.find_first_of(".[{ =")));
  }

  void step() {
    const char c = text[at];
    if (c == '"' || c == '\'') {
      skip_string();
      return;
    }
    if (c == '#') {
      while (at < text.size() && text[at] != '\n') ++at;
      return;
    }
    if (c == '\n') {
      ++line;
      if (open.empty()) {
        new_key();
        key_parts = 0;  // counted from the key's first character
      }
    } else if (c == '[' && open.empty() && in_key && key_parts == 0) {
      // A [table] or [[array of tables]] header: its parts replace the
      // current header's.
      key_start = at;
      header = 1;
      while (at + 1 < text.size() && text[at + 1] == '[') ++at;
      in_key = true;
      key_parts = 0;
      open.push_back('h');
    } else if (c == ']' && !open.empty() && open.back() == 'h') {
      open.pop_back();
      while (at + 1 < text.size() && text[at + 1] == ']') ++at;
      in_key = false;
    } else if (c == '.' && in_key) {
      if (!open.empty() && open.back() == 'h')
        ++header;
      else
        ++key_parts;
    } else if (c == '=' && in_key) {
      in_key = false;
    } else if (c == '[' || c == '{') {
      open.push_back(c);
      if (c == '{') new_key();
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
      in_key = false;
    } else if (c == ',' && !open.empty() && open.back() == '{') {
      new_key();
    } else if (in_key && key_parts == 0 && c != ' ' && c != '\t' && c != '\r') {
      key_parts = 1;
      key_start = at;
    }
    ++at;
  }
};

}  // namespace

void check_toml_depth(std::string_view text, std::string_view source_name) {
  DepthScan s;
  s.text = text;
  while (s.at < text.size()) {
    s.step();
    if (s.depth() > kMaxTomlDepth) s.too_deep(source_name);
  }
}

}  // namespace rampart::compare
