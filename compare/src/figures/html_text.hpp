// Text placed in the reports' HTML. Private to compare/.
#pragma once

#include <string>

#include "rampart/base/text.hpp"

namespace rampart::compare {

// `s` with &, <, > and " replaced by their entities.
inline std::string html_escape(const std::string& s) {
  return rampart::escape_markup(s);
}

}  // namespace rampart::compare
