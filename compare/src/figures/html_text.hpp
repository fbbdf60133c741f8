// Text placed in the reports' HTML. Private to compare/.
#pragma once

#include <string>

namespace rampart::compare {

// `s` with &, <, > and " replaced by their entities.
inline std::string html_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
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
        out += ch;
    }
  }
  return out;
}

}  // namespace rampart::compare
