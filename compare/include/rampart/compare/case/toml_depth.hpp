// A TOML document's nesting depth, measured before it is parsed: the
// parser recurses once per level of a table header, a dotted key, an array
// or an inline table, so a document 100 000 levels deep overflows its
// stack. The schema's deepest key has 3 levels; no case or study file
// needs more than a few.
#pragma once

#include <cstddef>
#include <string_view>

namespace rampart::compare {

inline constexpr std::size_t kMaxTomlDepth = 64;

// Throws InputError (exit 2) naming the line and the key when `text` nests
// deeper than kMaxTomlDepth. A lexical scan, linear in the text: strings
// and comments are skipped, and the depth at a point is the dotted parts
// of the current table header plus the open arrays and inline tables plus
// the dotted parts of the key being read.
void check_toml_depth(std::string_view text, std::string_view source_name);

}  // namespace rampart::compare
