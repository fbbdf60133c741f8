// rampart completion bash, rampart man: the completion script and the man
// page, generated from the command tree itself (cli/shell_files.hpp).
// They print to stdout and write no files.
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/shell_files.hpp"

namespace rampart::cli {
namespace {

const CLI::App& root_of(const CLI::App* app) {
  while (app->get_parent() != nullptr) app = app->get_parent();
  return *app;
}

}  // namespace

Command add_completion_command(CLI::App& app) {
  auto shell = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand(
      "completion",
      "print the shell completion script: eval \"$(rampart completion bash)\"");
  c->add_option("SHELL", *shell, "the shell (bash)")
      ->required()
      ->check(CLI::IsMember({"bash"}));
  // The lambda holds `shell`: the parser writes into it.
  return {c,
          [] { return std::nullopt; },
          [c, shell] { std::cout << bash_completion(root_of(c)); },
          {}};
}

Command add_man_command(CLI::App& app) {
  CLI::App* m = app.add_subcommand(
      "man", "print the man page (roff): rampart man | man -l -");
  return {m,
          [] { return std::nullopt; },
          [m] { std::cout << man_page(root_of(m)); },
          {}};
}

}  // namespace rampart::cli
