#include "cli/command_names.hpp"

namespace rampart::cli {

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* s : app.get_subcommands({}))
    names.push_back(s->get_name());
  return names;
}

std::vector<std::string> option_names(const CLI::App& app, bool short_names) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options({})) {
    for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
    if (short_names)
      for (const std::string& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

}  // namespace rampart::cli
