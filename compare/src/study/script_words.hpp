// Private: paths written into sweep.sbatch, quoted for the two readers of
// that file. bash runs its command lines (POSIX single quotes: nothing
// inside them is special but the closing quote); sbatch reads its #SBATCH
// lines itself (Slurm's own argument splitter: quotes group, a backslash
// escapes the next character inside quotes too, and an output file name
// is a pattern in which % starts a replacement, %% a literal %). A line
// break ends a line for both, and no quoting carries it, so a path with a
// control character is refused.
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "rampart/compare/core/output.hpp"

namespace rampart::compare {

// `path` as text, or InputError under `field` ("--out", "study") when it
// holds a control character (a newline would end the #SBATCH or command
// line it is written on and start one of its own).
inline std::string script_path(const std::filesystem::path& path,
                               const std::string& field) {
  const std::string text = path.string();
  const bool control =
      std::any_of(text.begin(), text.end(),
                  [](unsigned char c) { return c < 0x20 || c == 0x7f; });
  if (control)
    throw InputError(field + ": the path " + text +
                         " holds a control character (a newline ends a line "
                         "of sweep.sbatch and no quoting carries it)",
                     field);
  return text;
}

// One word for sh: in single quotes, each ' written as '\''.
inline std::string sh_quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// One argument of an #SBATCH line naming an output file: % doubled (a
// literal % in Slurm's file name pattern), \ and ' escaped with a
// backslash, the whole in single quotes.
inline std::string sbatch_file_quoted(const std::string& pattern_head,
                                      const std::string& pattern_tail) {
  std::string out = "'";
  for (char c : pattern_head) {
    if (c == '%') out += '%';
    if (c == '\\' || c == '\'') out += '\\';
    out += c;
  }
  return out + pattern_tail + "'";
}

// A job name of plain characters: anything else becomes _.
inline std::string sbatch_name(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
          c == '-'))
      c = '_';
  return out;
}

}  // namespace rampart::compare
