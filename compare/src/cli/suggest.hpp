// Names the mistake in a command line before it is parsed: the first
// unknown subcommand or option, with the nearest names the command does
// have ("did you mean"), as other command-line tools do.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rampart::cli {

// The message for the first unknown subcommand or option of argv under
// `root`, nullopt when every name is known (values and positional
// arguments are left to the parser). A token is taken for an option when
// it is "-" or "--" followed by a letter (so "-1" is a value).
std::optional<std::string> unknown_name(const CLI::App& root, int argc,
                                        const char* const* argv);

// The candidates nearest `name`, best first, at most three: those that
// start with it (or with all of it but its last letter), and those within
// an edit distance (insertions, deletions,
// substitutions and swaps of neighbours) of max(2, a third of its length).
std::vector<std::string> nearest_names(
    const std::string& name, const std::vector<std::string>& candidates);

}  // namespace rampart::cli
