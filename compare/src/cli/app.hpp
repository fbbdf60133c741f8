// The rampart command line as one object: every subcommand added, the
// arguments parsed, the chosen command run. main() is run_cli; the CLI
// fuzz target (fuzz/cli_parser_fuzz.cpp) builds the same object and stops
// after the checks, so what it exercises is what a user runs.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <ostream>
#include <vector>

#include "cli/command.hpp"

namespace rampart::cli {

class Cli {
 public:
  Cli();
  Cli(const Cli&) = delete;  // the commands hold pointers into app_
  Cli& operator=(const Cli&) = delete;

  // Parses argv (argv[0] the program name). The exit code when parsing
  // ends the program (--help and --version 0, a usage error 2, printed on
  // `out` and `err`); nullopt when a command was chosen.
  std::optional<int> parse(int argc, const char* const* argv, std::ostream& out,
                           std::ostream& err);

  // The command chosen by a parse that returned nullopt, else nullptr.
  const Command* chosen() const;

  // Runs the chosen command: 0, or the exit code its exception maps to
  // (error.json left in its output folder).
  int run() const;

  CLI::App& app() { return app_; }

 private:
  CLI::App app_;
  std::vector<Command> commands_;
};

// What `rampart` does with its arguments: parse, run, the exit code.
int run_cli(int argc, char** argv);

}  // namespace rampart::cli
