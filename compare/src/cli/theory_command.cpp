// rampart theory --phi DEG --delta DEG [--surface-points N] [--fan-lines N]
// [--json]: the earth pressure coefficients of the theory library's
// coefficient table, as a table or as JSON. Writes no files.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include "cli/commands.hpp"
#include "rampart/compare/core/output.hpp"
#include "rampart/theory/coefficient_table.hpp"

namespace rampart::cli {
namespace {

namespace th = rampart::theory;

struct TheoryArgs {
  th::CoefficientTableOptions table;
  bool json = false;
};

// The option that set each field of CoefficientTableOptions, to name in a
// refusal.
const std::map<std::string, std::string>& option_of_field() {
  static const std::map<std::string, std::string> m = {
      {"phi", "--phi"},
      {"delta", "--delta"},
      {"surface_points", "--surface-points"},
      {"fan_lines", "--fan-lines"}};
  return m;
}

void print_table(const th::CoefficientTable& t) {
  std::printf("phi = %g deg, delta = %g deg (normal components)\n",
              t.options.phi, t.options.delta);
  std::printf("%-12s %10s %10s\n", "", "Kp", "Ka");
  const std::pair<const char*, th::EarthPressure> rows[] = {
      {"rankine", t.rankine},
      {"coulomb", t.coulomb},
      {"powrie", t.powrie},
      {"sokolovskii", t.sokolovskii}};
  for (const auto& [name, k] : rows)
    std::printf("%-12s %10.5f %10.5f\n", name, k.Kp, k.Ka);
  std::printf(
      "sokolovskii net %d x %d; doubling it changes Kp by %.1e, Ka by "
      "%.1e (relative)\n",
      t.options.net.surface_points, t.options.net.fan_lines,
      t.Kp_change_on_refinement, t.Ka_change_on_refinement);
}

void run_theory(const TheoryArgs& a) {
  const th::CoefficientTable t = th::coefficient_table(a.table);
  using Kind = th::CoefficientTableStatus::Kind;
  if (t.status.kind == Kind::kInvalidInput) {
    const Invalid& why = t.status.invalid;
    throw compare::InputError(option_of_field().at(why.field) + ": " +
                              why.message());
  }
  if (!t.status.ok()) throw compare::SolveError(t.status.message);
  if (a.json)
    std::cout << th::coefficient_table_json(t).dump(2) << "\n";
  else
    print_table(t);
}

}  // namespace

Command add_theory_command(CLI::App& app) {
  auto a = std::make_shared<TheoryArgs>();
  CLI::App* theory = app.add_subcommand(
      "theory",
      "earth pressure coefficients (normal components) of a vertical wall "
      "with a horizontal backfill: Rankine, Coulomb, Powrie, Sokolovskii");
  theory
      ->add_option("--phi", a->table.phi,
                   "soil friction angle, deg, in (0, 90)")
      ->required();
  theory
      ->add_option("--delta", a->table.delta,
                   "wall friction angle, deg, in [0, phi]")
      ->required();
  theory->add_option("--surface-points", a->table.net.surface_points,
                     "characteristics from the surface (default 200)");
  theory->add_option("--fan-lines", a->table.net.fan_lines,
                     "characteristics in the wall-top fan (default 100)");
  theory->add_flag("--json", a->json, "print JSON instead of a table");
  return {theory,
          [] { return std::optional<std::filesystem::path>(); },
          [a] { run_theory(*a); },
          {}};
}

}  // namespace rampart::cli
