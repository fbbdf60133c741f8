// The names a command answers to below it: its subcommands and its
// options, in the order `--help` lists them. The suggestions for a
// misspelt name (suggest.hpp) and the completion script (shell_files.hpp)
// both read them here.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace rampart::cli {

std::vector<std::string> subcommand_names(const CLI::App& app);

// "--name" for every long name; with `short_names` also "-n" for the
// short ones, after each option's long names.
std::vector<std::string> option_names(const CLI::App& app, bool short_names);

}  // namespace rampart::cli
