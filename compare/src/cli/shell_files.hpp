// Files generated from the command line's own tree of commands and
// options, so that they never drift from it: the bash completion script
// (`rampart completion bash`) and the man page (`rampart man`), both
// installed by `cmake --install`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace rampart::cli {

// A bash script defining the completion of `rampart`: at each level the
// subcommands and options of the command typed so far, and file names
// where none matches (`complete -o default`).
std::string bash_completion(const CLI::App& root);

// The man page (roff, section 1): synopsis, every command with its
// description and options (type, default, help), exit status.
std::string man_page(const CLI::App& root);

}  // namespace rampart::cli
