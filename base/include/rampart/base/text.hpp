// Small text helpers shared by the readers of case files and options and
// the writers of HTML and XML.
#pragma once

#include <string>
#include <string_view>

namespace rampart {

// `s` without its leading and trailing spaces and tabs.
inline std::string_view trim_blanks(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

// `s` with &, <, > and " replaced by their entities: safe as HTML or XML
// text and inside a double-quoted attribute.
inline std::string escape_markup(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace rampart
