// The command-line options that stand for case keys (`--nodes` for
// dlo.nodes), declared once in one table (case_options.cpp). The table
// defines each command's options, applies what was given to the command's
// case, and names the option in a message about its key, so the option a
// user typed and the key it sets cannot drift apart.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rampart/compare/case/case_file.hpp"

namespace rampart::cli {

// What the table's options of one command parsed to, by option name.
class CaseOptionValues {
 public:
  // Storage for one option; which member is used follows the schema type
  // of its key (a pair of numbers, or a flag, as the table says).
  struct Slot {
    std::optional<double> real;
    std::optional<std::int64_t> integer;
    std::optional<std::string> text;
    std::vector<double> pair;
    bool flag = false;
  };

  Slot& operator[](std::string_view option);
  const Slot* find(std::string_view option) const;

 private:
  std::map<std::string, Slot, std::less<>> slots_;  // node-stable for CLI11
};

// Adds the table's options of `command` ("pack", "dlo wall", ...) to
// `app`, at this point of its help, bound to `values`. A command with no
// rows is a programmer error (std::logic_error).
void add_case_options(CLI::App* app, std::string_view command,
                      CaseOptionValues* values);

// Sets on `c`, in table order, the keys of every option of `command` that
// was given, and the table's command-line default of each that was not.
// A value breaking its key's rule throws InputError naming the key.
void apply_case_options(std::string_view command,
                        const CaseOptionValues& values, compare::Case* c);

// `e` with the names of the options of `command` that set e.key() in
// front ("--imc-area/--imc-circularity: packing.imc.mean = ..."); `e`
// itself when none does.
compare::InputError with_option_names(std::string_view command,
                                      const compare::InputError& e);

}  // namespace rampart::cli
